#!/usr/bin/env bash
# Runs the README's tour ("Five minutes with your own robot") as written: every fenced block whose
# info string is `sh tour`, in order, each with bash -euo pipefail in a fresh folder where `build`
# is the build tree and `share` the source tree's share/, then checks what each step leaves.
# Fails when a command of the README breaks, or when no block is found.
# Usage: tour_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
if [ "$#" -ne 2 ]; then
  echo "usage: $0 SOURCE_DIR BUILD_DIR" >&2
  exit 2
fi
src="$(cd "$1" && pwd)"
bld="$(cd "$2" && pwd)"
readme="$src/README.md"
[ -f "$readme" ] || { echo "tour: no $readme" >&2; exit 1; }
[ -x "$bld/app/wmr-tuner" ] || { echo "tour: no $bld/app/wmr-tuner" >&2; exit 1; }

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
ln -s "$bld" "$tmp/build"
ln -s "$src/share" "$tmp/share"

# Each `sh tour` block into its own file, step-1.sh, step-2.sh, …; a block must be closed.
awk -v dir="$tmp" '
  /^```sh tour[[:space:]]*$/ { if (inside) { print "tour: a block opens inside another at line " NR > "/dev/stderr"; exit 3 }
                               inside = 1; n++; file = dir "/step-" n ".sh"; printf "" > file; next }
  inside && /^```[[:space:]]*$/ { inside = 0; close(file); next }
  inside { print >> file }
  END { if (inside) { print "tour: the last block is not closed" > "/dev/stderr"; exit 3 }
        print n + 0 > (dir "/count") }
' "$readme"
count="$(cat "$tmp/count")"
expected=5
if [ "$count" -eq 0 ]; then
  echo "tour: found no fenced block with the info string 'sh tour' in $readme" >&2
  exit 1
fi
if [ "$count" -ne "$expected" ]; then
  echo "tour: found $count 'sh tour' blocks in $readme, expected $expected (update the checks below with the tour)" >&2
  exit 1
fi

fail() {
  echo "tour: step $1: $2" >&2
  echo "--- its output:" >&2
  cat "$tmp/step-$1.log" >&2 || true
  exit 1
}
# Runs step N in the folder; its stdout and stderr into step-N.log.
run_step() {
  local n="$1"
  if ! (cd "$tmp" && bash -euo pipefail "step-$n.sh") > "$tmp/step-$n.log" 2>&1; then
    fail "$n" "a command failed (exit code non-zero); the block was:
$(cat "$tmp/step-$n.sh")"
  fi
}
has() { grep -Eq "$2" "$tmp/step-$1.log" || fail "$1" "its output lacks /$2/"; }
exists() { [ -s "$tmp/$2" ] || fail "$1" "it did not leave $2"; }
# Valid JSON: python3 when there is one (share/setup.sh does not install it), else a grep for an
# object's start.
json_ok() {
  if command -v python3 > /dev/null; then
    python3 -c 'import json, sys; json.load(open(sys.argv[1]))' "$tmp/$2" 2>/dev/null || fail "$1" "$2 is not valid JSON"
  else
    grep -q '^{' "$tmp/$2" || fail "$1" "$2 does not start as a JSON object"
  fi
}

# 1: the scenario file.
run_step 1
exists 1 my-robot.json
json_ok 1 my-robot.json

# 2: one run with the starting gains: the table, an ok status, the report and the figures.
run_step 2
has 2 '^my-robot +paper-pid +ok '
has 2 '^ITAE '
has 2 '^Peaks over the samples'
for f in report.json report.md report.csv my-robot.csv my-robot-trajectory.png; do exists 2 "runs/first/$f"; done

# 3: the tuning: completed, and a report with its record and the convergence figure.
run_step 3
has 3 '^ITAE '
has 3 '^Tuning \(my-robot\): .*20 particles × 20 iterations.* status completed'
for f in report.json my-robot-pso.csv my-robot-convergence.png; do exists 3 "runs/tuned/$f"; done
json_ok 3 runs/tuned/report.json
grep -Eq '"status": *"completed"' "$tmp/runs/tuned/report.json" || fail 3 "runs/tuned/report.json has no completed tuning"

# 4: the Monte Carlo: its table, nothing diverged, its files.
run_step 4
has 4 '^monte carlo +samples +diverged'
has 4 '^my-robot +200 +0\.0 % '
for f in monte-carlo.json monte-carlo.md my-robot-mc.csv my-robot-mc-position-error.png; do exists 4 "runs/mc/$f"; done

# 5: the gains out: a --gains list of every gain, and a run with it on the step-1 scenario that
# scores what the tuning scored (the same table row, digit for digit).
run_step 5
exists 5 my-robot-gains.txt
grep -Eq '^Kp=[0-9.e+-]+,Ki=[0-9.e+-]+,Kd=[0-9.e+-]+,k1=[0-9.e+-]+,k2=[0-9.e+-]+,k3=[0-9.e+-]+,k4=[0-9.e+-]+$' \
  "$tmp/my-robot-gains.txt" || fail 5 "my-robot-gains.txt is not a --gains list of the seven gains"
exists 5 runs/again/report.json
json_ok 5 runs/again/report.json
tuned_row="$(grep -E '^my-robot +paper-pid ' "$tmp/step-3.log")"
again_row="$(grep -E '^my-robot +paper-pid ' "$tmp/step-5.log")" || fail 5 "no table row"
[ "$tuned_row" = "$again_row" ] || fail 5 "the gains taken out score otherwise than the tuning:
  $tuned_row
  $again_row"
if command -v python3 > /dev/null; then
  python3 - "$tmp" <<'EOF' || fail 5 "the re-run's report.json differs from the tuned one"
import json, sys
d = sys.argv[1]
tuned = json.load(open(d + "/runs/tuned/report.json"))["cases"][0]
again = json.load(open(d + "/runs/again/report.json"))["cases"][0]
assert again["gains"] == tuned["gains"] and again["mse"] == tuned["mse"] and again["itae"] == tuned["itae"]
EOF
fi

echo "tour: the README's $count tour steps ran as written and left what they should"
