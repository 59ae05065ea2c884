#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job: the paper's 2-DOF task
# solved in Bullet physics, with its frames, video and Fig. 6 plots.
#   scripts/demo.sh [OUT_DIR]     (default: out/arm2dof)
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out/arm2dof}"
scripts/setup.sh
./build/app/anticipate solve scenes/paper_arm2dof.yaml --seed 1 --out "$out" --frames --video --plots
echo "results: $out/summary.json, frames: $out/frames/, video: $out/video.mp4, plots: $out/plots/"
