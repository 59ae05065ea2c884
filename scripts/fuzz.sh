#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, in build-fuzz with clang) and runs each for a
# bounded time on a copy of its seed corpus (fuzz/corpus/<target>/). Any crash, leak,
# timeout (> 5 s for one input, 20 s for fuzz_solve's bounded solve), out-of-memory (> 2 GiB) or sanitizer report fails,
# and the input is kept in build-fuzz/findings/<target>/.
#   scripts/fuzz.sh [SECONDS_PER_TARGET]   (default 60)
# Prints one line per target: executions, executions/s, seconds, corpus size.
# FUZZ_TARGETS="fuzz_scene ..." picks targets; FUZZ_RUNS=N also stops a target after
# N executions (whichever comes first); FUZZ_MAX_LEN=BYTES caps the input size (longer
# seeds are cut to it; default: the largest seed); FUZZ_CORPUS_OUT=DIR
# keeps the grown corpora; FUZZ_TIMEOUT=SECONDS replaces the per-input limits (for a
# long run on a shared machine, where a starved process takes many times longer).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -lt 1 ]; then
  echo "usage: scripts/fuzz.sh [SECONDS_PER_TARGET]  (a whole number >= 1, got '$seconds')" >&2
  exit 2
fi
read -r -a targets <<<"${FUZZ_TARGETS:-fuzz_scene fuzz_solve fuzz_expression fuzz_run_files}"
# fuzz_solve reads scene files too: fuzz_scene's seed corpus and dictionary.
inputs_of() { if [ "$1" = fuzz_solve ]; then echo fuzz_scene; else echo "$1"; fi; }
runs_option=()
[ -n "${FUZZ_RUNS:-}" ] && runs_option=(-runs="$FUZZ_RUNS")
[ -n "${FUZZ_MAX_LEN:-}" ] && runs_option+=(-max_len="$FUZZ_MAX_LEN")

CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Release -DANTICIPATE_FUZZ=ON \
  -DANTICIPATE_BUILD_TESTS=OFF -DANTICIPATE_BUILD_BENCH=OFF >/dev/null
# Only the targets and the libraries they link (not the app, Bullet or the tests).
cmake --build build-fuzz -j2 --target "${targets[@]}" >&2

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
status=0
printf '%-16s %12s %9s %8s %8s\n' target executions exec/s seconds corpus
for t in "${targets[@]}"; do
  mkdir -p "$work/$t/corpus" "$work/$t/artifacts"
  cp fuzz/corpus/"$(inputs_of "$t")"/* "$work/$t/corpus/"
  dict=()
  [ -f "fuzz/$(inputs_of "$t").dict" ] && dict=(-dict="fuzz/$(inputs_of "$t").dict")
  # fuzz_solve runs a (bounded) solve per input: a longer limit for one input.
  limit=5
  [ "$t" = fuzz_solve ] && limit=20
  [ -n "${FUZZ_TIMEOUT:-}" ] && limit=$FUZZ_TIMEOUT
  start=$(date +%s)
  set +e
  ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0:quarantine_size_mb=64 UBSAN_OPTIONS=print_stacktrace=1 \
    LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0" \
    "build-fuzz/fuzz/$t" -max_total_time="$seconds" -timeout="$limit" -rss_limit_mb=2048 -print_final_stats=1 "${runs_option[@]}" \
    -artifact_prefix="$work/$t/artifacts/" "${dict[@]}" "$work/$t/corpus" >"$work/$t/log" 2>&1
  rc=$?
  set -e
  elapsed=$(( $(date +%s) - start ))
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/$t/log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$work/$t/log" | tail -1)
  corpus=$(find "$work/$t/corpus" -type f | wc -l)
  if [ -n "${FUZZ_CORPUS_OUT:-}" ]; then mkdir -p "$FUZZ_CORPUS_OUT/$t" && cp "$work/$t/corpus/"* "$FUZZ_CORPUS_OUT/$t/"; fi
  printf '%-16s %12s %9s %8s %8s\n' "$t" "${runs:-?}" "${rate:-?}" "$elapsed" "$corpus"
  if [ "$rc" -ne 0 ]; then
    status=1
    mkdir -p "build-fuzz/findings/$t"
    cp "$work/$t/artifacts/"* "build-fuzz/findings/$t/" 2>/dev/null || true
    echo "fuzz: $t FAILED (exit $rc); inputs in build-fuzz/findings/$t/; the report:" >&2
    grep -A30 -m1 -E "ERROR|runtime error|Abort|deadly signal|timeout|out-of-memory" "$work/$t/log" >&2 || tail -40 "$work/$t/log" >&2
  fi
done
exit "$status"
