#!/usr/bin/env bash
# Fails on an include in core/ that points up (or sideways) a layer of core/layers.txt, and on any
# include of Qt or of ui/ or app/ headers in core/; with --ui, on an include in a folder of ui/
# that ui/layers.txt does not allow (another ui folder, app/, or Qt beyond QtCore where the table
# says "qt: core").
# Usage: check_layers.sh CORE_DIR                      check core/
#        check_layers.sh --ui UI_DIR CORE_DIR QTCORE_DIR   check ui/ (QTCORE_DIR: Qt's QtCore headers)
#        check_layers.sh --self-test                   show that bad includes are caught (the check can fail)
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

check_ui() {
  local ui="$1" core="$2" qtcore="$3" bad=0 line folder deps qt file inc target name
  declare -A allowed qt_rule
  local core_layers=" "
  for dir in "$core"/*/; do core_layers+="$(basename "$dir") "; done
  while IFS= read -r line; do
    [[ "$line" =~ ^([a-z_]+):([^|]*)\|[[:space:]]*qt:[[:space:]]*(.*)$ ]] || continue
    folder="${BASH_REMATCH[1]}"
    allowed[$folder]=" $folder ${BASH_REMATCH[2]} "
    qt_rule[$folder]=" ${BASH_REMATCH[3]} "
  done < "$ui/layers.txt"
  for dir in "$ui"/*/; do
    folder="$(basename "$dir")"
    if [[ -z "${allowed[$folder]+x}" ]]; then
      echo "layering: ui/$folder is not a folder of ui/layers.txt" >&2
      bad=1
      continue
    fi
    for file in "$dir"*.hpp "$dir"*.cpp; do
      [[ -e "$file" ]] || continue
      name="ui/$folder/$(basename "$file")"
      while IFS= read -r inc; do
        target="${inc%%/*}"
        if [[ "$inc" != */* ]]; then
          echo "layering: $name includes \"$inc\" without its folder" >&2
          bad=1
        elif [[ "$core_layers" == *" $target "* ]]; then
          :  # any layer of the core
        elif [[ "${allowed[$folder]}" != *" $target "* ]]; then
          echo "layering: $name includes \"$inc\": ui/$folder may include only core/ and ui/${allowed[$folder]}" >&2
          bad=1
        fi
      done < <(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$file")
      [[ "${qt_rule[$folder]}" == *" core "* ]] || continue
      while IFS= read -r inc; do
        if [[ "${qt_rule[$folder]}" == *" $inc "* ]]; then continue; fi
        if [[ "$inc" == Q* && -e "$qtcore/$inc" ]]; then continue; fi
        if [[ "$inc" == Q* || "$inc" == qwt* || "$inc" == GL/* ]]; then
          echo "layering: $name includes <$inc>: ui/$folder may include only QtCore (and${qt_rule[$folder]#* core})" >&2
          bad=1
        fi
      done < <(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*<\([^>]*\)>.*/\1/p' "$file")
    done
  done
  # The window is given its registry (app/ passes the built-in one): nothing in ui/ reaches for it.
  while IFS= read -r line; do
    echo "layering: ${line#"$ui"/} calls builtinRegistry(): ui/ takes the registry it is given" >&2
    bad=1
  done < <(grep -rn --include='*.hpp' --include='*.cpp' 'builtinRegistry()' "$ui" | cut -d: -f1,2)
  return $bad
}

if [[ "${1:-}" == "--ui" ]]; then
  check_ui "$2" "$3" "$4"
  echo "layering: every include in ui/'s folders is one ui/layers.txt allows"
  exit 0
fi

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
  # ui/: a widget in a "qt: core" folder, a folder it may not include, a window header.
  mkdir -p "$tmp/ui/doc" "$tmp/ui/pan" "$tmp/qt/QtCore"
  touch "$tmp/qt/QtCore/QObject"
  printf 'doc: | qt: core QUndoStack\npan: doc | qt: widgets\n' > "$tmp/ui/layers.txt"
  printf '#include <QObject>\n#include <QUndoStack>\n#include <vector>\n#include "low/a.hpp"\n' > "$tmp/ui/doc/d.hpp"
  printf '#include <QWidget>\n#include "doc/d.hpp"\n' > "$tmp/ui/pan/p.hpp"
  printf '#include "low/a.hpp"\n' > "$tmp/core/low/a.hpp"
  check_ui "$tmp/ui" "$tmp/core" "$tmp/qt/QtCore" || { echo "layering self-test: a clean ui/ was refused" >&2; exit 1; }
  printf '#include <QObject>\n#include <QWidget>\n' > "$tmp/ui/doc/d.hpp"
  if check_ui "$tmp/ui" "$tmp/core" "$tmp/qt/QtCore" 2>/dev/null; then echo "layering self-test: a widget in a core-only ui folder passed" >&2; exit 1; fi
  printf '#include "pan/p.hpp"\n' > "$tmp/ui/doc/d.hpp"
  if check_ui "$tmp/ui" "$tmp/core" "$tmp/qt/QtCore" 2>/dev/null; then echo "layering self-test: an include of a ui folder not allowed passed" >&2; exit 1; fi
  printf '#include "main_window.hpp"\n' > "$tmp/ui/doc/d.hpp"
  if check_ui "$tmp/ui" "$tmp/core" "$tmp/qt/QtCore" 2>/dev/null; then echo "layering self-test: a window header in a ui folder passed" >&2; exit 1; fi
  printf '#include <QObject>\nint n = builtinRegistry().controllers().size();\n' > "$tmp/ui/doc/d.hpp"
  if check_ui "$tmp/ui" "$tmp/core" "$tmp/qt/QtCore" 2>/dev/null; then echo "layering self-test: builtinRegistry() in ui/ passed" >&2; exit 1; fi
  echo "layering self-test: upward and Qt includes are caught, in core/ and in ui/'s folders"
  exit 0
fi
check "$1"
echo "layering: every include in core/ points to its own layer or one below"
