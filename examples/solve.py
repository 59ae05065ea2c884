#!/usr/bin/env python3
"""The hierarchical learner from Python, as `anticipate solve` runs it.

    PYTHONPATH=build/python /usr/bin/python3 examples/solve.py [scenes/paper_arm2dof.yaml] [--seed 1] [--backend bullet]
        [--set trials=20 --set model_prior=false]
"""
import argparse

import numpy as np

import anticipate


def setting(text):
    name, sep, value = text.partition("=")
    if not sep or not name:
        raise argparse.ArgumentTypeError(f"--set takes NAME=VALUE, got {text!r}")
    return name, value


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scene", nargs="?", default="paper_arm2dof")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--backend", default="bullet", choices=anticipate.backends())
    parser.add_argument("--config", default="default")
    parser.add_argument("--set", type=setting, action="append", default=[], metavar="NAME=VALUE")
    args = parser.parse_args()
    summary, trajectory = anticipate.solve(args.scene, seed=args.seed, backend=args.backend, config=args.config,
                                           set=dict(args.set))
    print(f"{summary['scene']}: {'SOLVED' if summary['solved'] else 'NOT SOLVED'} ({summary['status']}) in "
          f"{summary['iterations']} iterations, sequence {' '.join(summary['sequence'])}, "
          f"final error {summary['final_error']:.4g}, trace {summary['trace_hash']}")
    x, loc = trajectory["x"], trajectory["location"]
    switches = np.flatnonzero(np.diff(loc)) + 1
    print(f"trajectory: {len(x)} points over {trajectory['t'][-1]:.3f} s; location switches at t = "
          + ", ".join(f"{trajectory['t'][i]:.3f}" for i in switches))
    return 0 if summary["solved"] else 3


if __name__ == "__main__":
    raise SystemExit(main())
