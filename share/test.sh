#!/usr/bin/env bash
# The test suite. Installs what is missing, builds with tests in build/ (Release) and runs ctest:
# the unit, command-line and window tests, the golden outputs, the README's tour and every fuzz
# target's regression inputs and seed corpus, replayed without clang (tests/fuzz/README.md).
#   share/test.sh --all   then also: the core tests under AddressSanitizer + UBSan (build-asan/);
#                         the libFuzzer targets (clang, ASan + UBSan, build-fuzz/) over their
#                         regression inputs and for 6 s each from the seed corpus; and the tests
#                         that start threads under ThreadSanitizer (build-tsan/, zero reports:
#                         tests/tsan/README.md). CI (.ci/run) runs --all.
# Exit code non-zero on any failure; 2 on an unknown argument.
set -euo pipefail
all=0
for arg in "$@"; do
  case "$arg" in
    --all) all=1 ;;
    -h|--help) sed -n '2,10p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "test.sh: unknown argument '$arg' (expected --all, or nothing)" >&2; exit 2 ;;
  esac
done
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"

if [ "$all" = 1 ]; then
  wmr_install_packages "${WMR_BUILD_PACKAGES[@]}" "${WMR_TEST_PACKAGES[@]}" "${WMR_SANITIZER_PACKAGES[@]}"
else
  wmr_install_packages "${WMR_BUILD_PACKAGES[@]}" "${WMR_TEST_PACKAGES[@]}"
fi
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
chmod 700 "$XDG_RUNTIME_DIR"

echo "== Release build with tests (build/)" >&2
wmr_build "$WMR_ROOT/build" all -DCMAKE_BUILD_TYPE=Release -DWMR_BUILD_TESTS=ON
ctest --test-dir "$WMR_ROOT/build" --output-on-failure -j "$(wmr_jobs)"
[ "$all" = 1 ] || exit 0

echo "== AddressSanitizer + UBSan build of the core tests (build-asan/)" >&2
wmr_build "$WMR_ROOT/build-asan" wmr_core_tests -DCMAKE_BUILD_TYPE=RelWithDebInfo -DWMR_BUILD_TESTS=ON \
  -DWMR_BUILD_APP=OFF -DWMR_SANITIZE=ON
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$WMR_ROOT/build-asan" --output-on-failure -j "$(wmr_jobs)" -L core

echo "== libFuzzer targets, ASan + UBSan (build-fuzz/): regression inputs, then 6 s of fuzzing each" >&2
CC=clang-14 CXX=clang++-14 wmr_build "$WMR_ROOT/build-fuzz" wmr_fuzz_targets -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DWMR_FUZZ=ON -DWMR_BUILD_APP=OFF
"$WMR_ROOT/tests/fuzz/run.sh" "$WMR_ROOT/build-fuzz" 6

echo "== ThreadSanitizer build of the tests that start threads (build-tsan/): zero reports" >&2
wmr_build "$WMR_ROOT/build-tsan" wmr_tsan_tests -DCMAKE_BUILD_TYPE=RelWithDebInfo -DWMR_BUILD_TESTS=ON -DWMR_TSAN=ON
TSAN_OPTIONS="suppressions=$WMR_ROOT/tests/tsan/suppressions.txt:halt_on_error=0:exitcode=66:second_deadlock_stack=1" \
  ctest --test-dir "$WMR_ROOT/build-tsan" --output-on-failure -j "$(wmr_jobs)"
