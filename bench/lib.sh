# Shared by the bench/ scripts (sourced, not run).
# bench_records OUT_DIR LOG -- ARGS...: `anticipate bench ARGS --out OUT_DIR`, its table in
# LOG, after removing OUT_DIR (an older sweep's files must not stay beside this one's
# records). Exit 4 (some runs unsolved) still leaves whole records and is accepted;
# anything else stops the calling script with bench's status.
bench_records() {
  local dir=$1 log=$2 code=0
  shift 3
  rm -rf "${dir:?}"
  "${bin:?}" bench "$@" --out "$dir" > "$log" || code=$?
  if [ "$code" -ne 0 ] && [ "$code" -ne 4 ]; then
    echo "$(basename "$0"): bench exited $code (see $log)" >&2
    exit "$code"
  fi
}
# aggregate_records OUT_DIR RUNS...: `anticipate aggregate` into OUT_DIR/aggregate.txt
# (exit 4, some runs unsolved, accepted).
aggregate_records() {
  local dir=$1 code=0
  shift
  "${bin:?}" aggregate "$@" --out "$dir" > "$dir/aggregate.txt" || code=$?
  [ "$code" -eq 0 ] || [ "$code" -eq 4 ] || exit "$code"
}
