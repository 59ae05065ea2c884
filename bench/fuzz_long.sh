#!/usr/bin/env bash
# The long fuzz run: scripts/fuzz.sh with SECONDS per target (default 900, enough for
# well over a million executions of each target on this machine), its table appended
# to bench/results/fuzz/runs.txt with the date and commit. Run it niced on a shared
# machine:   nice bench/fuzz_long.sh [SECONDS_PER_TARGET]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-900}"
mkdir -p bench/results/fuzz
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
set +e
scripts/fuzz.sh "$seconds" | tee "$log"
rc=${PIPESTATUS[0]}
set -e
{
  echo "# $(date -u +%Y-%m-%dT%H:%M:%SZ) commit $(git rev-parse --short HEAD 2>/dev/null || echo '?')" \
       "seconds per target $seconds, exit $rc"
  cat "$log"
  echo
} >>bench/results/fuzz/runs.txt
exit "$rc"
