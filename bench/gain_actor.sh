#!/usr/bin/env bash
# Regenerates bench/results/learning/gain_actor/: the `learning` preset with the gain
# actor (td.policy = gain_actor: Eq. 7 times a learned gain, learning/gain_actor.h) and
# the worst-corner exit value (td.exit = worst) it learns from, as one more variant of
# bench/preset_ablation.sh: the test split's instances and seed, each run paired with the
# preset's own committed record and with the model's runs of the same instances (model
# only and model + refit, in bench/results/learning/preset_ablation/). The table is
# gain_actor.md, the curves bench/results/learning/curves/gain_actor/.
#   bench/gain_actor.sh [FAMILY ...]   (default: relocate2dof carriage1dof physics2dof)
# About 6 minutes on a 2-core machine with THREADS=2 for the three families (measured).
set -euo pipefail
cd "$(dirname "$0")/.."
VARIANTS="gain_actor:td_policy=gain_actor,exit_value=worst" MODEL_RUNS=0 \
  MODEL_DIR=bench/results/learning/preset_ablation OUT=${OUT:-bench/results/learning/gain_actor} TABLE=gain_actor.md \
  CURVES=${CURVES:-bench/results/learning/curves/gain_actor} exec bash bench/preset_ablation.sh "$@"
