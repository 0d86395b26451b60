#!/usr/bin/env bash
# Set up a Debian 12 machine, build the release preset and run every test through ctest, then
# the sanitizer pass (what CI runs). GUI and render tests need a display: the release suite runs
# inside one Xvfb server.
#
#   ./scripts/test.sh [CTEST ARGS]     release build and the whole suite, then the sanitizer
#                                      pass below (CTEST ARGS apply to both)
#   ./scripts/test.sh --release-only [CTEST ARGS]
#                                      only the release build and suite
#   ./scripts/test.sh --sanitizers [CTEST ARGS]
#                                      only the sanitizer pass: the `asan` preset (-O1 -g1 with
#                                      AddressSanitizer, LeakSanitizer and UndefinedBehavior-
#                                      Sanitizer, without the GUI layers and the benchmark) and
#                                      the suites listed in sanitizer_suites below
#                                      (ROTORTWIN_SANITIZER_SUITES=all: every non-GUI suite)
#   ./scripts/test.sh --with-sanitizers  the same as no option (kept for old habits)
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

# The suites of the sanitizer pass in CI: every non-GUI suite, i.e. the readers, the signal
# layer and modal identification (what parses outside input or indexes raw sample buffers), the
# model file's suites, the sim, twin and live suites, and the CLI's suites, which start the
# rotortwin-cli of this build (built with the sanitizers too, so a report of the CLI a test
# starts fails the pass even where the test expects a non-zero exit). Not here: the suites that
# link the workbench or the views (test_twin_front_ends, test_twin_cli_run_documents,
# live_front_ends_test, live_session_runup_test, test_views_decimation: Qt Widgets and Charts
# are not configured in this preset), the arch tests, which scan the source tree and run no
# RotorTwin code, and test_cli_help, which starts rotortwin-cli for every command's --help, man
# page and completion only (438 s under the sanitizers on this machine against 10 s in
# release: the instrumented start-up and exit of each of its processes; no input is parsed). Measured on this 2-core machine (gcc 12.2, asan preset): the io, signal,
# modal and model suites about 20 CPU-min to build cold and 3 to run; the sim, twin and live
# suites 22 CPU-min to build (partly from ccache) and 18 to run (test_faults_runup_fit 305 s,
# test_response_live 251 s); rotortwin-cli and the 12 CLI suites 8 CPU-min to build with the
# twin library already built (17 estimated cold) and about 4 to run. A fresh clone's whole run
# (release suite, this pass with 66 suites, before test_cli_help left it) took 46 min here. The release suite, this
# pass and the fuzz pass took 43 min here on a fresh clone with a warm ccache (CI: 60 min with
# the sim and twin suites, before the CLI's were added).
sanitizer_suites=(
  test_model_file test_model_validation test_model_mesh
  io_mat_test io_lvm_test io_csv_test io_uff_test io_wav_test io_channelmap_test
  io_measured_vectors_test io_atomic_file_test io_truncation_test
  io_vector_table_test io_inconsistency_test
  test_signal_spectrum test_signal_orbit test_signal_keyphasor test_signal_overall
  test_signal_bearing test_signal_bearing_calibration test_signal_cwru
  modal_synthetic_test modal_hammer_test modal_realdata_test
  test_sim_beam test_sim_modal test_sim_damping test_sim_conditioning
  test_response_harmonic test_response_time test_response_speed_control test_response_rotor
  test_response_live
  test_faults_identify test_faults_models test_faults_rub test_faults_monitor test_faults_study
  test_faults_timeforce test_faults_crack test_faults_updating test_faults_runup_fit
  test_estimation_tracking test_estimation_mqtt test_estimation_live_twin test_balancing
  test_twin_conventions test_twin_attached_measurements test_twin_run_document
  live_revolution_tracker_test live_stream_test live_mqtt_test io_fuzz_corpus_test
  test_sim_cli test_sim_conditioning_cli test_response_cli io_cli_test test_signal_cli
  modal_cli_test test_faults_cli test_faults_forcefile_cli test_estimation_cli
  test_balancing_campaign test_cli_kill live_cli_test
)

# True for an AddressSanitizer report of the MAT v7.3 child (rotortwin-mat73-reader) whose error
# lies inside libhdf5: the first stack frame that is not the sanitizer's own is in
# libhdf5_serial.so. The sanitizer's frames (interceptors such as memcpy) are those in the
# runtime's library or, linked statically, in the program without a source line (all of
# RotorTwin's code in it has line tables, -g1). That is the library failing on a damaged file,
# which the child exists to contain (README, "MAT v7.3 files"; the parent reports the file as
# damaged), e.g. tests/fuzz/corpus/mat/regress-hdf5-use-after-free-in-attr-open.mat (checked:
# its report is contained; the same report with a RotorTwin frame first, or of another program,
# is not). Any other report of the child (RotorTwin's or matio's code, UBSan) fails the pass.
contained_in_libhdf5() {
  case "$(basename "$1")" in asan.rotortwin-mat73-reader.*) ;; *) return 1 ;; esac
  local frame
  frame=$(grep -E '^ +#[0-9]+ 0x' "$1" |
    grep -v -E '\(/[^ ]*(/rotortwin-mat73-reader|/lib(a|ub)san\.so[.0-9]*)\+0x[0-9a-f]+\)$' |
    head -n 1)
  [[ "$frame" == *libhdf5* ]]
}

run_sanitizers() {
  # The GUI layers are not configured: their suites are not part of this pass (Qt Widgets and
  # VTK under ASan take hours on 2 cores); the benchmark is left out of the build as well.
  # -O1 rather than the `dev` preset's -O0: Eigen code unoptimised runs 10-50x slower, and -g1
  # (line tables) is all a sanitizer's stack trace needs; both keep the cold build cheap.
  cmake --preset asan "${launcher[@]}" >/dev/null
  local targets=(--target "${sanitizer_suites[@]}")
  local select=(-R "^($(
    IFS='|'
    echo "${sanitizer_suites[*]}"
  ))\$")
  if [ "${ROTORTWIN_SANITIZER_SUITES:-}" = all ]; then
    targets=()
    select=(-L "unit|data")
  fi
  echo "test.sh: building the asan preset (CPU time below)"
  time cmake --build --preset asan -j "$(nproc)" "${targets[@]}"
  # Every AddressSanitizer, LeakSanitizer and UndefinedBehaviorSanitizer report of every process
  # (a test, or a rotortwin-cli a test starts, whose exit code the test may expect to be non-zero
  # and whose standard error it may only search) is written to a file here, and any file fails
  # the pass (but see contained_in_libhdf5). UBSan honours log_path because the `asan` preset
  # links GCC's runtimes statically (ROTORTWIN_SANITIZER_STATIC_RUNTIME, cmake/RotorTwinTarget.cmake);
  # it also stops the process at its first report with exit code 66.
  local reports=$PWD/build/asan/sanitizer-reports
  rm -rf "$reports"
  mkdir -p "$reports"
  # detect_leaks: LeakSanitizer at exit (suppressions: library singletons only, each with its
  # reason).
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1:log_path=$reports/asan:log_exe_name=1"
  export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:exitcode=66:log_path=$reports/ubsan:log_exe_name=1"
  # QtTest's own watchdog (300 s by default) is moved out of the way of ctest's TIMEOUT.
  export QTEST_FUNCTION_TIMEOUT=86400000
  local status=0
  echo "test.sh: the suites under the sanitizers (CPU time below)"
  time (cd build/asan && ctest --output-on-failure -j "$(nproc)" "${select[@]}" "$@") || status=$?
  local report
  for report in "$reports"/*; do
    [ -e "$report" ] || continue
    if contained_in_libhdf5 "$report"; then
      echo "test.sh: contained in the MAT v7.3 child (libhdf5 on a damaged file, not a failure):"
      echo "  $(basename "$report"): $(grep -m1 '^SUMMARY' "$report" || true)"
      continue
    fi
    echo "test.sh: sanitizer report $(basename "$report"):"
    cat "$report"
    status=1
  done
  if [ "$status" -eq 0 ]; then
    echo "test.sh: sanitizer pass clean (no report)"
  fi
  return "$status"
}

mode=all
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
