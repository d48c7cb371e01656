#!/usr/bin/env bash
# Build the libFuzzer harnesses (clang, ASan + UBSan) in build-fuzz/ and run
# each for SECONDS seconds (default 60) on its checked-in seeds
# (tests/fuzz/corpus/<harness>/) with its dictionary, two at a time.
#   ./scripts/fuzz.sh [SECONDS] [--runs N] [HARNESS...]
# --runs N: stop each harness after N executions instead (README "Fuzzing"
# reports a 10^6-execution run). New inputs go to build-fuzz/corpus/<harness>/
# (the seeds are never changed); a crash or sanitizer report leaves its input
# in build-fuzz/artifacts/ and makes the script exit 1.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=60
runs=""
harnesses=()
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs=$2; shift 2 ;;
    [0-9]*) seconds=$1; shift ;;
    *) harnesses+=("$1"); shift ;;
  esac
done
[ ${#harnesses[@]} -gt 0 ] || harnesses=(fuzz_legacy_vtk fuzz_vtu fuzz_msh fuzz_check fuzz_node_file fuzz_cell_file fuzz_selection)
./scripts/install-deps.sh --fuzz
mkdir -p build-fuzz/artifacts build-fuzz/logs
# The build's output is kept in a log and shown when it fails (clang may refuse what g++ takes).
if ! { CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DPILLOW_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo &&
       cmake --build build-fuzz -j "$(nproc)"; } > build-fuzz/logs/build.log 2>&1; then
  grep -E 'error|FAILED' build-fuzz/logs/build.log | head -20 >&2
  echo "fuzz.sh: the clang build of the harnesses failed (build-fuzz/logs/build.log)" >&2
  exit 1
fi
dict_of() {
  case "$1" in
    fuzz_legacy_vtk) echo tests/fuzz/legacy_vtk.dict ;;
    fuzz_vtu) echo tests/fuzz/vtu.dict ;;
    fuzz_msh) echo tests/fuzz/msh.dict ;;
    fuzz_check) echo tests/fuzz/check.dict ;;
    fuzz_selection) echo tests/fuzz/selection.dict ;;
    *) echo "" ;;
  esac
}
run_one() {
  local h=$1 dict limit
  dict=$(dict_of "$h")
  mkdir -p "build-fuzz/corpus/$h"
  if [ -n "$runs" ]; then limit="-runs=$runs"; else limit="-max_total_time=$seconds"; fi
  ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "build-fuzz/tests/fuzz/$h" $limit -rss_limit_mb=2048 -max_len=65536 -timeout=20 -print_final_stats=1 \
    -artifact_prefix="build-fuzz/artifacts/$h-" ${dict:+-dict=$dict} "build-fuzz/corpus/$h" "tests/fuzz/corpus/$h" \
    > "build-fuzz/logs/$h.log" 2>&1
}
status=0
pids=()
names=()
for h in "${harnesses[@]}"; do
  run_one "$h" &
  pids+=($!)
  names+=("$h")
  if [ ${#pids[@]} -ge "$(nproc)" ]; then
    wait "${pids[0]}" || status=1
    pids=("${pids[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || status=1; done
printf '%-18s %12s %10s %8s  %s\n' harness executions seconds corpus result
for h in "${names[@]}"; do
  log=build-fuzz/logs/$h.log
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  secs=$(grep -o 'Done [0-9]* runs in [0-9]* second' "$log" | grep -o 'in [0-9]*' | grep -o '[0-9]*' || echo "$seconds")
  corpus=$(ls "build-fuzz/corpus/$h" | wc -l)
  if grep -qE 'ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error:|SUMMARY: ' "$log"; then
    result="FINDING (see $log, build-fuzz/artifacts/)"
    status=1
  else
    result=ok
  fi
  printf '%-18s %12s %10s %8s  %s\n' "$h" "$execs" "$secs" "$corpus" "$result"
done
exit $status
