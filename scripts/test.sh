#!/usr/bin/env bash
# Set up a Debian 12 machine, build the release preset and run every test through ctest (what CI
# runs). GUI and render tests need a display: the release suite runs inside one Xvfb server.
#
#   ./scripts/test.sh [CTEST ARGS]     release build and the whole suite
#   ./scripts/test.sh --with-sanitizers [CTEST ARGS]
#                                      the same, then the sanitizer pass below (CTEST ARGS
#                                      apply to both)
#   ./scripts/test.sh --sanitizers [CTEST ARGS]
#                                      only the sanitizer pass: the `asan` preset (-O1 -g1 with
#                                      AddressSanitizer, LeakSanitizer and UndefinedBehavior-
#                                      Sanitizer, without the GUI layers and the benchmark) and
#                                      every suite it builds (labels unit and data)
#
# The sanitizer pass is not yet part of the default (CI) run until it has been measured in full
# on a cold build (see README, Builds).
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
  # -O1 rather than the `dev` preset's -O0: Eigen code unoptimised runs 10-50x slower, and -g1
  # (line tables) is all a sanitizer's stack trace needs; both keep the cold build cheap.
  cmake --preset asan "${launcher[@]}" >/dev/null
  echo "test.sh: building the asan preset (CPU time below)"
  time cmake --build --preset asan -j "$(nproc)"
  # Every report of every process (a test, or a rotortwin-cli a test starts, whose exit code
  # the test may expect to be non-zero) is written to a file here, and any file fails the pass.
  local reports=$PWD/build/asan/sanitizer-reports
  rm -rf "$reports"
  mkdir -p "$reports"
  # detect_leaks: LeakSanitizer at exit (suppressions: library singletons only, each with its
  # reason). halt_on_error: the first UB report stops the process.
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1:log_path=$reports/asan"
  export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:log_path=$reports/ubsan"
  # QtTest's own watchdog (300 s by default) is moved out of the way of ctest's TIMEOUT.
  export QTEST_FUNCTION_TIMEOUT=86400000
  local status=0
  echo "test.sh: the suites under the sanitizers (CPU time below)"
  time (cd build/asan && ctest --output-on-failure -j "$(nproc)" -L "unit|data" "$@") || status=$?
  local report
  for report in "$reports"/*; do
    [ -e "$report" ] || continue
    echo "test.sh: sanitizer report $(basename "$report"):"
    cat "$report"
    status=1
  done
  if [ "$status" -eq 0 ]; then
    echo "test.sh: sanitizer pass clean (no report)"
  fi
  return "$status"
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
