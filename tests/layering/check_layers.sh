#!/usr/bin/env bash
# Fails on an include in core/ that points up (or sideways) a layer of core/layers.txt, and on any
# include of Qt or of ui/ or app/ headers in core/.
# Usage: check_layers.sh CORE_DIR        check the tree
#        check_layers.sh --self-test     show that a bad include is caught (the check can fail)
set -euo pipefail

check() {
  local core="$1" bad=0 line layer deps file inc target
  declare -A allowed
  while IFS= read -r line; do
    [[ "$line" =~ ^([a-z]+):(.*)$ ]] || continue
    layer="${BASH_REMATCH[1]}"
    deps="${BASH_REMATCH[2]}"
    allowed[$layer]=" $layer $deps "
  done < "$core/layers.txt"
  for dir in "$core"/*/; do
    layer="$(basename "$dir")"
    if [[ -z "${allowed[$layer]+x}" ]]; then
      echo "layering: core/$layer is not a layer of core/layers.txt" >&2
      bad=1
      continue
    fi
    for file in "$dir"*.hpp "$dir"*.cpp; do
      [[ -e "$file" ]] || continue
      while IFS= read -r inc; do
        target="${inc%%/*}"
        if [[ "$inc" != */* ]]; then
          echo "layering: core/$layer/$(basename "$file") includes \"$inc\" without its layer folder" >&2
          bad=1
        elif [[ "${allowed[$layer]}" != *" $target "* ]]; then
          echo "layering: core/$layer/$(basename "$file") includes \"$inc\": $layer may include only${allowed[$layer]}" >&2
          bad=1
        fi
      done < <(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$file")
      if grep -qE '^[[:space:]]*#[[:space:]]*include[[:space:]]*<Q' "$file"; then
        echo "layering: core/$layer/$(basename "$file") includes Qt" >&2
        bad=1
      fi
    done
  done
  return $bad
}

if [[ "${1:-}" == "--self-test" ]]; then
  tmp="$(mktemp -d)"
  trap 'rm -rf "$tmp"' EXIT
  mkdir -p "$tmp/core/low" "$tmp/core/high"
  printf 'low:\nhigh: low\n' > "$tmp/core/layers.txt"
  printf '#include "low/a.hpp"\n' > "$tmp/core/high/b.hpp"
  printf '#include "low/a.hpp"\n' > "$tmp/core/low/a.cpp"
  check "$tmp/core" || { echo "layering self-test: a clean tree was refused" >&2; exit 1; }
  printf '#include "high/b.hpp"\n' > "$tmp/core/low/a.hpp"
  if check "$tmp/core" 2>/dev/null; then echo "layering self-test: an upward include passed" >&2; exit 1; fi
  printf '#include "low/a.hpp"\n#include <QString>\n' > "$tmp/core/low/a.hpp"
  if check "$tmp/core" 2>/dev/null; then echo "layering self-test: a Qt include passed" >&2; exit 1; fi
  echo "layering self-test: upward and Qt includes are caught"
  exit 0
fi
check "$1"
echo "layering: every include in core/ points to its own layer or one below"
