#!/usr/bin/env python3
"""Env.step calls per second from Python against bare C++ Plant::Step calls on the same
scene, backend and time step, in one process (the binding overhead as a ratio).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_throughput.py [--steps 200000] > bench/results/python/throughput.txt

Env.step here includes what an episode does: input clipping, the transition request,
the reward, the end checks and the observation dict; episodes that end are reset
(a reset builds a fresh plant; its cost is counted separately). Median of --repeats.
"""
import argparse
import os
import platform
import statistics
import time

import numpy as np

import anticipate


def env_rate(scene, backend, steps):
    env = anticipate.Env(scene, backend=backend)
    env.reset(seed=1)
    # Small inputs keep the arm inside the invariant (few resets); one action reused
    # so that drawing actions is not timed.
    action = np.array([0.05, 0.05, 0.0])
    resets = 0
    start = time.perf_counter()
    for _ in range(steps):
        _, _, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            env.reset()
            resets += 1
    return steps / (time.perf_counter() - start), resets, env.time_step


def reset_rate(scene, backend, count):
    env = anticipate.Env(scene, backend=backend)
    start = time.perf_counter()
    for k in range(count):
        env.reset(seed=k)
    return count / (time.perf_counter() - start)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", default="paper_arm2dof")
    parser.add_argument("--steps", type=int, default=200_000)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    scene = anticipate.load_scene(args.scene)
    print(f"# {platform.node()} {platform.processor() or platform.machine()}, Python {platform.python_version()}, "
          f"numpy {np.__version__}; scene {args.scene}, {args.steps} steps, median of {args.repeats}; "
          f"load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    print("backend   | Env.step from Python | C++ Plant::Step | ratio (C++ / Python) | Env.reset | resets in run")
    for backend in anticipate.backends():
        py, cc, resets = [], [], 0
        for _ in range(args.repeats):
            rate, resets, dt = env_rate(scene, backend, args.steps)
            py.append(rate)
            cc.append(anticipate._plant_step_rate(scene, backend, dt, args.steps))
        p, c = statistics.median(py), statistics.median(cc)
        r = reset_rate(scene, backend, 2000)
        print(f"{backend:9} | {p:12,.0f} steps/s ({1e6 / p:5.2f} us) | {c:10,.0f} steps/s ({1e6 / c:5.2f} us) | "
              f"{c / p:6.2f}x (overhead {1e6 / p - 1e6 / c:5.2f} us/step) | {r:8,.0f}/s | {resets}")


if __name__ == "__main__":
    main()
