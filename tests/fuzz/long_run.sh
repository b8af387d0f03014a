#!/usr/bin/env bash
# The documented long run: every target for RUNS executions (default 10^6), JOBS targets at a
# time, each from its seed corpus with its dictionary. Prints per target the executions, the
# corpus it grew to and the wall time; any crash, leak, timeout (> 5 s) or OOM fails it.
# Usage: long_run.sh BUILD_DIR [RUNS] [JOBS]
set -uo pipefail
build="$1"
runs="${2:-1000000}"
jobs="${3:-2}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
work="$(mktemp -d)"
export ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 QT_QPA_PLATFORM=offscreen
one() {
  local bin="$1" target dict
  target="$(basename "$bin")"; target="${target#fuzz_}"
  dict="$here/cli.dict"; case "$target" in scenario|session) dict="$here/json.dict" ;; recorded_csv) dict="$here/csv.dict" ;; esac
  mkdir -p "$work/$target"; cp "$here/corpus/$target"/* "$work/$target"/
  local start=$SECONDS
  if "$bin" -runs="$runs" -timeout=5 -rss_limit_mb=2048 -dict="$dict" -print_final_stats=1 \
       -artifact_prefix="$work/$target-" "$work/$target" > "$work/$target.log" 2>&1; then
    echo "$target: $(grep -o 'number_of_executed_units: *[0-9]*' "$work/$target.log" | grep -o '[0-9]*$') executions," \
         "corpus $(ls "$work/$target" | wc -l) inputs, $((SECONDS - start)) s, no failure"
  else
    echo "$target: FAILED after $((SECONDS - start)) s; see $work/$target.log"
  fi
}
export -f one; export work here runs
ls "$build"/tests/fuzz/fuzz_* | xargs -P "$jobs" -I{} bash -c 'one {}'
