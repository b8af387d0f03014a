#!/usr/bin/env bash
# Runs every libFuzzer target for SECONDS each: first over its regression inputs (tests/fuzz/
# regressions/<target>/, every input a fuzzer ever found), then fuzzing from the seed corpus
# (tests/fuzz/corpus/<target>/) with the key dictionary, in a scratch copy so the repository's
# corpus stays as it is. Fails on any crash, leak, timeout (> 5 s an input) or out-of-memory.
# Usage: run.sh BUILD_DIR SECONDS
set -euo pipefail
build="$1"
seconds="$2"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
artifacts="$build/fuzz-artifacts"  # what a failing run found, kept for tests/fuzz/regressions/
mkdir -p "$artifacts"
export ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export QT_QPA_PLATFORM=offscreen
for bin in "$build"/tests/fuzz/fuzz_*; do
  name="$(basename "$bin")"
  target="${name#fuzz_}"
  dict="$here/cli.dict"
  case "$target" in scenario|session) dict="$here/json.dict" ;; recorded_csv) dict="$here/csv.dict" ;; esac
  if [ -d "$here/regressions/$target" ] && [ -n "$(ls -A "$here/regressions/$target")" ]; then
    "$bin" -runs=0 "$here/regressions/$target"/* > "$scratch/$target.regressions.log" 2>&1 ||
      { echo "fuzz: $target fails on a regression input:" >&2; tail -30 "$scratch/$target.regressions.log" >&2; exit 1; }
  fi
  mkdir -p "$scratch/$target"
  cp "$here/corpus/$target"/* "$scratch/$target"/
  if ! "$bin" -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 -dict="$dict" -print_final_stats=1 \
        -artifact_prefix="$artifacts/$target-" "$scratch/$target" > "$scratch/$target.log" 2>&1; then
    echo "fuzz: $target found a failure; the input is in the log below (add it to tests/fuzz/regressions/$target/):" >&2
    tail -40 "$scratch/$target.log" >&2
    exit 1
  fi
  echo "fuzz: $target: $(grep -o 'stat::number_of_executed_units: *[0-9]*' "$scratch/$target.log" | grep -o '[0-9]*$') executions in ${seconds} s, no failure"
done
