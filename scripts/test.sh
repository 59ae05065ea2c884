#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite with ctest: first
# the release build, then (unless --fast) the AddressSanitizer + UBSan build.
set -euo pipefail
cd "$(dirname "$0")/.."
fast=0
[ "${1:-}" = "--fast" ] && fast=1

scripts/setup.sh
# The tests' own extra packages (not the demo's, so not in setup.sh): PyTorch and an
# optimised BLAS for the flat RL baselines' smoke test (python/tests/test_baselines.py).
scripts/install_packages.sh test python3-torch libopenblas0-pthread
ctest --test-dir build --output-on-failure -j2

if [ "$fast" -eq 0 ]; then
  scripts/setup.sh --sanitize
  # The golden trace hashes (tests/golden/) and the model-wrong families' learning
  # (ModelWrong.*: whole Bullet solves with TD) run in the release build above: 40
  # whole solves, several minutes more under ASan, for the same arithmetic.
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0" \
    ctest --test-dir build-asan --output-on-failure -j2 -E '^(Table/GoldenTrace|ModelWrong)\.'
  # A short, bounded fuzz run of every target (fuzz/, scripts/fuzz.sh): any crash,
  # leak, sanitizer report or hang fails.
  scripts/fuzz.sh 20
fi
