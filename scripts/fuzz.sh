#!/usr/bin/env bash
# Builds the libFuzzer targets of the readers (clang-14, AddressSanitizer + UBSan) and runs each
# for SECONDS_PER_TARGET (default 60) on its seed corpus fuzz/corpus/<target>/, one after the
# other. New inputs go to a temporary working corpus, never into the repository; a crash, a hang
# (more than 10 s on one input), a leak or more than 2 GB of memory leaves its input in
# $SKELHEX_FUZZ_BUILD/artifacts/ and makes the script fail once every target has run.
#
#   scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET ...]     targets: the folders of fuzz/corpus/
#   Without targets, every reader is fuzzed; surface_repair (the repair of every surface the OBJ
#   reader accepts, whose CGAL build takes minutes) runs only when named.
#   SKELHEX_FUZZ_RUNS=N   also stop each target after N executions
#   SKELHEX_FUZZ_BUILD    build folder (default build-fuzz)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
build=${SKELHEX_FUZZ_BUILD:-build-fuzz}
jobs=$(nproc)

targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for dir in fuzz/corpus/*/; do
    [ "$(basename "$dir")" = surface_repair ] || targets+=("$(basename "$dir")")
  done
fi

cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSKELHEX_FUZZ=ON \
  -DCMAKE_CXX_COMPILER=clang++-14 >/dev/null
cmake --build "$build" -j "$jobs" --target "${targets[@]/#/fuzz_}"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
artifacts="$build/artifacts"
mkdir -p "$artifacts"
options=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
         -artifact_prefix="$artifacts/")
[ -n "${SKELHEX_FUZZ_RUNS:-}" ] && options+=(-runs="$SKELHEX_FUZZ_RUNS")

failed=()
printf '%-14s %12s %8s %10s  %s\n' target executions seconds "exec/s" result
for target in "${targets[@]}"; do
  mkdir -p "$work/$target"
  dict=()
  [ -f "fuzz/dict/$target.dict" ] && dict=(-dict="fuzz/dict/$target.dict")
  log="$work/$target.log"
  start=$(date +%s%N)
  status=0
  ASAN_OPTIONS=detect_leaks=1 \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$build/fuzz/fuzz_$target" "${options[@]}" "${dict[@]}" "$work/$target" \
    "fuzz/corpus/$target" >"$log" 2>&1 || status=$?
  elapsed=$((($(date +%s%N) - start) / 1000000000))
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  result=clean
  if [ "$status" -ne 0 ]; then
    result="FAILED (exit $status): $(grep -m1 -E 'ERROR|SUMMARY|Test unit written' "$log" || true)"
    cp "$log" "$artifacts/$target.log"
    failed+=("$target")
  fi
  printf '%-14s %12s %8s %10s  %s\n' "$target" "${runs:-?}" "$elapsed" "${rate:-?}" "$result"
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzzing found problems in: ${failed[*]} (inputs and logs in $artifacts/)" >&2
  exit 1
fi
