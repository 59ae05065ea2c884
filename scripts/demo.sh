#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job: the paper's 2-DOF task.
#   scripts/demo.sh [OUT_DIR]     (default: out/arm2dof)
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out/arm2dof}"
scripts/setup.sh
./build/app/anticipate solve scenes/paper_arm2dof.yaml --out "$out"
