#!/usr/bin/env bash
# Set up a Debian 12 machine, build the release preset and run every test through ctest (what CI
# runs). GUI and render tests need a display: the release suite runs inside one Xvfb server.
#
#   ./scripts/test.sh [CTEST ARGS]     release build and the whole suite
#   ./scripts/test.sh --with-sanitizers [CTEST ARGS]
#                                      the same, then the sanitizer pass below (CTEST ARGS
#                                      apply to both)
#   ./scripts/test.sh --sanitizers [CTEST ARGS]
#                                      only the sanitizer pass: `dev` preset (Debug, ASan and
#                                      UBSan, LeakSanitizer with the commented suppressions of
#                                      tests/sanitizers/lsan.supp) without the GUI layers, the
#                                      non-GUI suites (labels unit and data)
#
# The sanitizer pass is not yet part of the default (CI) run: only 15 of the non-GUI suites have
# been seen to pass under it, and its clean build plus run on 2 cores is estimated at 40-60 min
# on top of the 25 min release stage, too close to CI's 90 min budget until it is measured.
#
# Both builds go through ccache when it is installed (CCACHE_DIR is honoured), so a CI machine
# that keeps its cache rebuilds only what changed.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/format.sh --check

launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi

run_sanitizers() {
  # The GUI layers are not configured: their suites are not part of this pass (Qt Widgets and
  # VTK under ASan take hours on 2 cores); the benchmark is left out of the build as well.
  cmake --preset dev -DROTORTWIN_BUILD_GUI=OFF "${launcher[@]}" >/dev/null
  cmake --build --preset dev -j "$(nproc)"
  # detect_leaks: LeakSanitizer at exit. halt_on_error: the first UB report fails the test.
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1"
  export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  # Debug code under ASan runs 5-20x slower than release: each test's ctest TIMEOUT is 8x its
  # release value in this build (tests/CMakeLists.txt), and that is the limit; QtTest's own
  # watchdog (300 s by default, and in Qt 6.4 it also fired on the sum of a suite's functions)
  # is moved out of its way.
  export QTEST_FUNCTION_TIMEOUT=86400000
  (cd build/dev && ctest --output-on-failure -j "$(nproc)" -L "unit|data" "$@")
}

mode=release
case "${1:-}" in
  --sanitizers) mode=sanitizers; shift ;;
  --with-sanitizers) mode=all; shift ;;
  --release-only) mode=release; shift ;;
esac

if [ "$mode" != sanitizers ]; then
  cmake --preset release "${launcher[@]}" >/dev/null
  cmake --build --preset release -j "$(nproc)"
  (cd build/release && xvfb-run -a -s "-screen 0 1600x1000x24" \
    ctest --output-on-failure --timeout 600 -j "$(nproc)" "$@")
fi
if [ "$mode" != release ]; then
  echo "test.sh: the non-GUI suites under AddressSanitizer and UndefinedBehaviorSanitizer"
  run_sanitizers "$@"
fi
