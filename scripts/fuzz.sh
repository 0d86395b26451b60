#!/usr/bin/env bash
# Build the libFuzzer targets (preset `fuzz`, clang) and run each for a bounded time from its
# corpus in tests/fuzz/corpus/<target>. New inputs go to a scratch folder, not into the tree;
# a crash input is kept in build/fuzz/crashes/<target>/ and fails the run (copy it into the
# corpus, where io_fuzz_corpus_test replays it in the normal suite, once it is fixed).
#   ./scripts/fuzz.sh [SECONDS_PER_TARGET]   (default 25)
#   FUZZ_SCALE=K ./scripts/fuzz.sh ...       (K times the fixed executions, for a longer search)
#   FUZZ_SEED=S ./scripts/fuzz.sh ...        (another input sequence; CI uses seed 1)
# Each target runs a fixed number of executions (about 20 s each on this machine) with a fixed
# seed and no corpus reload, so its input sequence does not depend on the machine's speed: CI
# replays exactly the inputs that passed here before landing (measured: two runs of 60000
# executions with -seed=1 -reload=0 add the same 2156 units; with the default reload they did
# not, and a slower or faster CI machine met inputs never run here). SECONDS_PER_TARGET is an
# upper bound that stops a target on a machine much slower than this one.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-25}"
# fuzz_mat: MAT v7.3 files are read in a child process (src/io/MatIsolatedReader.h), so a crash
# of libhdf5 1.10.8 itself on a damaged file (the heap-use-after-free in H5O__attr_open_by_name
# that kept this target out of the list) ends the child and is the reader's "file is damaged"
# error; each v7.3 input starts a child (about 30 ms of CPU), hence its small count.
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0"
targets=(csv lvm uff channelmap model wav mat vectortable vectormapping vectorsfile project)
# Executions per target: about 20 s each here (2-core Debian 12 VM, clang 14).
declare -A runs=([csv]=400000 [lvm]=250000 [uff]=350000 [channelmap]=350000 [model]=90000
  [wav]=140000 [mat]=1000 [vectortable]=60000 [vectormapping]=200000 [vectorsfile]=350000 [project]=45000)
scale="${FUZZ_SCALE:-1}"
seed="${FUZZ_SEED:-1}"
built=(csv lvm uff channelmap model wav mat vectortable vectormapping vectorsfile project)
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$(nproc)" --target "${built[@]/#/fuzz_}"
passed=0
failed=0
for t in "${targets[@]}"; do
  scratch="build/fuzz/scratch/$t"
  crashes="build/fuzz/crashes/$t"
  rm -rf "$scratch"
  mkdir -p "$scratch" "$crashes"
  log="build/fuzz/$t.log"
  # -rss_limit_mb: a reader that tries to allocate gigabytes is a finding too.
  if build/fuzz/tests/fuzz/fuzz_"$t" -runs=$((runs[$t] * scale)) -reload=0 -seed="$seed" \
    -max_total_time=$((seconds * scale * 3)) -rss_limit_mb=2048 \
    -timeout=60 -print_final_stats=1 -artifact_prefix="$crashes/" \
    "$scratch" "tests/fuzz/corpus/$t" >"$log" 2>&1; then
    passed=$((passed + 1))
    result=ok
  else
    failed=$((failed + 1))
    result=FAILED
    tail -40 "$log"
  fi
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  echo "fuzz_$t: $result, $execs executions (seed $seed)"
done
echo "fuzz: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
