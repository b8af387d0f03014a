#!/usr/bin/env bash
# Shared by run.sh and test.sh: installs the Debian packages the build needs (only the missing
# ones, so a second run installs nothing) and configures + builds the project in build/.
# Usage (sourced): wmr_install_packages PKG...; wmr_build DIR TARGET [CMAKE_ARGS...]
set -euo pipefail

WMR_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

# What a Release build needs on a bare Debian 12: the core, the headless app and its figures
# (Qwt plots, the OSMesa robot view, and a font so that figures have text: without one, offscreen rendering draws no text at all).
WMR_BUILD_PACKAGES=(g++ make cmake pkg-config libeigen3-dev nlohmann-json3-dev libboost-dev libpagmo-dev libnlopt-cxx-dev qtbase5-dev libqt5svg5-dev
  libqwt-qt5-dev libosmesa6-dev fonts-dejavu-core)
# What the tests and benchmarks need on top (share/test.sh).
WMR_TEST_PACKAGES=(libgtest-dev libbenchmark-dev xvfb xauth)
# What share/test.sh --all needs on top: clang-14 for the libFuzzer targets. libclang-rt-14-dev
# holds clang's ASan/UBSan and libFuzzer runtimes (libclang_rt.fuzzer-x86_64.a,
# libclang_rt.asan-*.a): clang-14 only recommends it, so an install with --no-install-recommends
# (as here) lacks it and the fuzz targets fail to link on a fresh Debian 12.
WMR_SANITIZER_PACKAGES=(clang-14 libclang-rt-14-dev libfuzzer-14-dev)
wmr_missing_packages() {
  local pkg
  for pkg in "$@"; do
    if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
      echo "$pkg"
    fi
  done
}

wmr_install_packages() {
  local missing
  missing=$(wmr_missing_packages "$@")
  [ -z "$missing" ] && return 0
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1; then sudo=(sudo); else
      echo "setup: these packages are missing and I am not root (and there is no sudo): $missing" >&2
      return 1
    fi
  fi
  echo "setup: installing $(echo $missing)" >&2
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q >&2
  # shellcheck disable=SC2086
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $missing >&2
}

wmr_jobs() { nproc 2>/dev/null || echo 2; }

# wmr_build BUILD_DIR TARGET [extra cmake args]: configure once (or when args change), build.
wmr_build() {
  local dir="$1" target="$2"
  shift 2
  local stamp="$dir/.wmr-configure-args" args="$*"
  if [ ! -f "$dir/CMakeCache.txt" ] || [ "$(cat "$stamp" 2>/dev/null)" != "$args" ]; then
    cmake -S "$WMR_ROOT" -B "$dir" "$@" >&2
    echo "$args" > "$stamp"
  fi
  cmake --build "$dir" --target "$target" -j "$(wmr_jobs)" >&2
}
