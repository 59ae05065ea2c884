#!/usr/bin/env python3
"""One baseline training run on the flat task (docs/baselines.md):

    PYTHONPATH=build/python /usr/bin/python3 bench/baselines/train.py ppo relocate2dof:test:3 \
        --backend analytic --seed 1 --budget 500000 --curve curve.jsonl --result runs.jsonl

Appends one JSON line per evaluation to --curve and the run's record to --result
(both optional; without --result the record is printed).
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import torch  # noqa: E402

from ppo import PPOConfig, train_ppo  # noqa: E402
from sac import SACConfig, train_sac  # noqa: E402

ALGOS = {"ppo": (train_ppo, PPOConfig), "sac": (train_sac, SACConfig)}


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("algo", choices=sorted(ALGOS))
    p.add_argument("id", help="an anticipate.make id: FAMILY:SPLIT:K or a shipped scene")
    p.add_argument("--backend", default="analytic", choices=["analytic", "bullet"])
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--budget", type=int, default=500_000, help="env samples (control steps)")
    p.add_argument("--eval-every", type=int, default=25_000)
    p.add_argument("--curve", help="append evaluation rows (JSONL) here")
    p.add_argument("--result", help="append the run record (JSONL) here")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="a hyper-parameter")
    a = p.parse_args(argv)
    torch.set_num_threads(1)
    train, Config = ALGOS[a.algo]
    cfg = Config()
    for item in a.set:
        name, _, value = item.partition("=")
        if not hasattr(cfg, name):
            p.error(f"--set: {a.algo} has no hyper-parameter {name!r} (known: {sorted(vars(cfg))})")
        setattr(cfg, name, type(getattr(cfg, name))(value))
    curve_file = open(a.curve, "a") if a.curve else None

    def log(row):
        if curve_file:
            curve_file.write(json.dumps(row) + "\n")
            curve_file.flush()
        print(f"{a.algo} {a.id} {row['samples']:>8d} samples: eval success {row['eval_success']!s:5} "
              f"return {row['eval_return']:10.2f}  train episodes {row['train_episodes']} "
              f"(successes {row['train_successes']})  cpu {row['cpu_seconds']:.0f} s", file=sys.stderr, flush=True)

    result, _ = train(a.id, a.backend, a.seed, a.budget, a.eval_every, cfg, log=log)
    line = json.dumps(result)
    if a.result:
        with open(a.result, "a") as f:
            f.write(line + "\n")
    else:
        print(line)
    if curve_file:
        curve_file.close()


if __name__ == "__main__":
    main()
