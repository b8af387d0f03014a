#!/usr/bin/env bash
# Quick start: installs what is missing, builds a Release build in build/, and runs
#   build/app/wmr-tuner ARGS
# With no ARGS it opens the window when there is a display, and otherwise writes the headless
# report of the paper's six cases into ./out.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"

wmr_install_packages "${WMR_BUILD_PACKAGES[@]}"
wmr_build "$WMR_ROOT/build" wmr-tuner -DCMAKE_BUILD_TYPE=Release
if [ "$#" -eq 0 ] && [ -z "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  echo "run.sh: no display: writing the headless report of the six cases into ./out" >&2
  set -- --headless --scenario paper --out ./out
fi
exec "$WMR_ROOT/build/app/wmr-tuner" "$@"
