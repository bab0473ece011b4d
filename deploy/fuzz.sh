#!/usr/bin/env bash
# deploy/fuzz.sh [SECONDS] [BUILD_DIR]: builds the libFuzzer targets of tests/fuzz in a separate clang build dir
# (default build-fuzz; -DDRAGFLEET_FUZZ=ON instruments every library with ASan + UBSan + coverage), runs each target
# for SECONDS (default 600) on a fresh copy of its corpus (tests/fuzz/corpus/<target>/), and reports per target the
# executions, the crashes (0 expected; inputs kept under BUILD_DIR/fuzz-run/<target>/artifacts/) and, with
# DRAGFLEET_FUZZ_COVERAGE=1 (llvm-cov and llvm-profdata needed), the line coverage of its reader by the final corpus:
# the same build then also carries clang's source-based coverage instrumentation, and each final corpus is replayed
# once (-runs=0) to write the profile.
# Exits non-zero on any crash. Environment: DRAGFLEET_FUZZ_JOBS (build jobs, default 2), DRAGFLEET_FUZZ_TARGETS
# (space-separated subset, e.g. "oem_reader scenario"), DRAGFLEET_FUZZ_PARALLEL (targets fuzzed at once, default 1),
# DRAGFLEET_FUZZ_ARGS (extra libFuzzer flags, e.g. -max_len=4096).
set -euo pipefail
seconds="${1:-600}"
src_dir="$(cd "$(dirname "$0")/.." && pwd)"
build_dir="${2:-$src_dir/build-fuzz}"
jobs="${DRAGFLEET_FUZZ_JOBS:-2}"
all_targets="oem_reader state_vector_reader strict_json scenario options_codec http_target service_handle tle_reader omm_reader"
targets="${DRAGFLEET_FUZZ_TARGETS:-$all_targets}"

command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ not found (libFuzzer needs clang)" >&2; exit 2; }

coverage="${DRAGFLEET_FUZZ_COVERAGE:-0}"
if [ "$coverage" = 1 ] && ! { command -v llvm-cov >/dev/null && command -v llvm-profdata >/dev/null; }; then
  echo "fuzz.sh: DRAGFLEET_FUZZ_COVERAGE=1 needs llvm-cov and llvm-profdata" >&2
  exit 2
fi
cov_flags=""
[ "$coverage" = 1 ] && cov_flags="-fprofile-instr-generate -fcoverage-mapping"
CC=clang CXX=clang++ cmake -S "$src_dir" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DDRAGFLEET_FUZZ=ON -DDRAGFLEET_BUILD_TESTS=ON -DDRAGFLEET_BUILD_WEB=OFF -DDRAGFLEET_BUILD_BENCH=OFF \
  -DCMAKE_CXX_FLAGS="$cov_flags" -DCMAKE_EXE_LINKER_FLAGS="${cov_flags:+-fprofile-instr-generate}" >/dev/null
build_targets=()
for t in $targets; do build_targets+=("fuzz_$t"); done
cmake --build "$build_dir" -j "$jobs" --target "${build_targets[@]}"

run_dir="$build_dir/fuzz-run"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
failed=0
summary=()
fuzz_one() {  # target: fuzzes it, writes its summary line to $run_dir/$1/summary.txt
  local t="$1" work="$run_dir/$1" rc execs cov crashes corpus_n line
  rm -rf "$work"
  mkdir -p "$work/corpus" "$work/artifacts"
  cp "$src_dir/tests/fuzz/corpus/$t/"* "$work/corpus/" 2>/dev/null || true
  echo "=== fuzz_$t: ${seconds} s ==="
  set +e
  (cd "$work" && LLVM_PROFILE_FILE="$work/fuzzing.profraw" "$build_dir/tests/fuzz/fuzz_$t" \
     -max_total_time="$seconds" -print_final_stats=1 -artifact_prefix="$work/artifacts/" ${DRAGFLEET_FUZZ_ARGS:-} \
     "$work/corpus" >"$work/log.txt" 2>&1)
  rc=$?
  set -e
  execs="$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/log.txt" | grep -o '[0-9]*$' | tail -1 || true)"
  cov="$(grep -o 'cov: [0-9]*' "$work/log.txt" | tail -1 | grep -o '[0-9]*$' || true)"
  crashes="$(find "$work/artifacts" -type f | wc -l)"
  if [ "$rc" -ne 0 ] && [ "$crashes" -eq 0 ]; then crashes=1; fi
  corpus_n="$(find "$work/corpus" -type f | wc -l)"
  line="fuzz_$t: executions=${execs:-?} crashes=$crashes edges(cov)=${cov:-?} corpus=$corpus_n exit=$rc"
  if [ "$rc" -ne 0 ]; then
    tail -n 60 "$work/log.txt"
    line="$line  (log: $work/log.txt, inputs: $work/artifacts/)"
  fi
  echo "$line" | tee "$work/summary.txt"
}
parallel="${DRAGFLEET_FUZZ_PARALLEL:-1}"
running=0
for t in $targets; do
  fuzz_one "$t" &
  running=$((running + 1))
  if [ "$running" -ge "$parallel" ]; then
    wait -n || true
    running=$((running - 1))
  fi
done
wait || true
for t in $targets; do
  line="$(cat "$run_dir/$t/summary.txt" 2>/dev/null || echo "fuzz_$t: no result")"
  case "$line" in *"exit=0"*) ;; *) failed=1 ;; esac
  summary+=("$line")
done

# Line coverage of the readers by the final corpora (the same build, instrumented for coverage too).
if [ "$coverage" = 1 ]; then
  for t in $targets; do
    bin="$build_dir/tests/fuzz/fuzz_$t"
    (cd "$run_dir/$t" && LLVM_PROFILE_FILE="$run_dir/$t/cov.profraw" "$bin" -runs=0 "$run_dir/$t/corpus" \
       >"$run_dir/$t/coverage-run.txt" 2>&1) || true
    llvm-profdata merge -sparse "$run_dir/$t/cov.profraw" -o "$run_dir/$t/cov.profdata"
    echo "--- line coverage, fuzz_$t ---"
    llvm-cov report "$bin" -instr-profile="$run_dir/$t/cov.profdata" \
      -ignore-filename-regex='/usr/|tests/fuzz/' | grep -E '^Filename|ingest/|strict_json|oem_reader|state_vector_reader|scenario|_codec|daemon/(http_message|router|service)|sgp4/|^TOTAL' || true
  done
fi

echo "=== summary (${seconds} s per target) ==="
printf '%s\n' "${summary[@]}"
exit "$failed"
