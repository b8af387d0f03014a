#!/usr/bin/env bash
# Fails when the program's outputs differ in any byte from the recorded ones (tests/golden/expected),
# the version string and wall times excepted. A refactor must pass this unchanged.
# Usage: check.sh WMR_TUNER
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
"$here/record.sh" "$1" "$tmp"
for name in untuned tuned compare; do
  if ! diff -r "$here/expected/$name" "$tmp/$name" > "$tmp/diff.txt"; then
    echo "golden: the outputs of '$name' changed:" >&2
    head -40 "$tmp/diff.txt" >&2
    exit 1
  fi
done
echo "golden: untuned, tuned and compare outputs are byte-identical to the recorded ones"
