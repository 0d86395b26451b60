#!/usr/bin/env bash
# Set up a Debian 12 machine, build the release preset, run every test through ctest.
# GUI and render tests need a display: the whole suite runs inside one Xvfb server.
#
#   ./scripts/test.sh [CTEST ARGS]     release build, the whole suite (what CI runs)
#   ./scripts/test.sh --sanitizers     `dev` preset (Debug, AddressSanitizer and
#                                      UndefinedBehaviorSanitizer, LeakSanitizer with the
#                                      commented suppressions of tests/sanitizers/lsan.supp),
#                                      the non-GUI suites (labels unit and data)
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/format.sh --check
if [ "${1:-}" = "--sanitizers" ]; then
  shift
  # The GUI layers are not built: their suites are not part of this mode.
  cmake --preset dev -DROTORTWIN_BUILD_GUI=OFF >/dev/null
  cmake --build --preset dev -j "$(nproc)"
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1"
  export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  cd build/dev
  ctest --output-on-failure --timeout 900 -j "$(nproc)" -L "unit|data" "$@"
  exit 0
fi
./scripts/build.sh release
cd build/release
xvfb-run -a -s "-screen 0 1600x1000x24" \
  ctest --output-on-failure --timeout 600 -j "$(nproc)" "$@"
