#!/usr/bin/env bash
# Records the program's observable outputs into DIR, normalised so that only what may change
# between two identical runs is masked: the version string and wall times.
# Usage: record.sh WMR_TUNER DIR
# The cases: the six paper cases untuned; a tuned run (paper preset, seed 1, two cases);
# a tuned paper-pid/fopid comparison on one case. Figures are left out (--no-figures): the
# reports and series carry every number.
set -euo pipefail
bin="$1"
dir="$2"
mkdir -p "$dir"
version="$("$bin" --version | awk '{print $2}')"
version_re="${version//./\\.}"

normalise() {  # masks the version and wall times in place, and the output folder in stdout
  local file="$1" out="$2"
  sed -i -e "s/${version_re}/<version>/g" \
         -e 's/"wall_time_s": [0-9.eE+-]*/"wall_time_s": "<wall>"/g' \
         -e 's/evaluations in [0-9.]* s/evaluations in <wall> s/g' \
         -e "s#${out}#<out>#g" "$file"
}

run() {  # run NAME ARGS...: stdout and every written file into $dir/NAME
  local name="$1"
  shift
  local out="$dir/$name"
  local rc=0
  # The program makes the folder whole (and holding nothing else), so stdout is moved in after.
  "$bin" --headless --no-figures --out "$out" "$@" > "$dir/$name.stdout" 2>/dev/null || rc=$?
  echo "exit $rc" >> "$dir/$name.stdout"
  mkdir -p "$out"
  mv "$dir/$name.stdout" "$out/stdout.txt"
  for f in "$out"/*; do normalise "$f" "$out"; done
}

run untuned --scenario paper
run tuned --tune --threads 2 --preset paper --seed 1 --scenario circle-1 --scenario line-2
run compare --compare paper-pid,fopid --tune --threads 2 --scenario infinity-2
