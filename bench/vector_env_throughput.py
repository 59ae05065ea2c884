#!/usr/bin/env python3
"""Steps/s of anticipate.VectorEnv with 1 and 2 threads against one Env, and the
per-env-step cost through the vector API against bare C++ Plant::Step, on one scene
and backend, in one process (issue 23's targets: >= 1.8x with 2 threads, <= 1.2x).

    PYTHONPATH=build/python /usr/bin/python3 bench/vector_env_throughput.py > bench/results/python/vector_env_throughput.txt

Every configuration runs once per round and rounds alternate the configurations, so a
shared machine's load falls on all of them alike; the table gives medians over rounds
and the ratios are of those medians. The action is small and fixed ([0.05, 0.05, 0]:
few episodes end; ended ones are reset, counted in). "2 Python threads" is two
threading.Thread each stepping its own Env (Env.step releases the GIL). "cores used"
is the process's CPU seconds per wall second (median over rounds): below 2 for a
two-thread configuration, the machine did not give this process a second core.
"""
import argparse
import os
import platform
import statistics
import threading
import time

import numpy as np

import anticipate

ACTION = np.array([0.05, 0.05, 0.0])


def env_rate(scene, backend, steps):
    env = anticipate.Env(scene, backend=backend)
    env.reset(seed=1)
    start = time.perf_counter()
    for _ in range(steps):
        _, _, terminated, truncated, _ = env.step(ACTION)
        if terminated or truncated:
            env.reset()
    return steps / (time.perf_counter() - start)


def python_threads_rate(scene, backend, steps):
    envs = [anticipate.Env(scene, backend=backend) for _ in range(2)]
    for e in envs:
        e.reset(seed=1)

    def run(env):
        for _ in range(steps):
            _, _, terminated, truncated, _ = env.step(ACTION)
            if terminated or truncated:
                env.reset()

    threads = [threading.Thread(target=run, args=(e,)) for e in envs]
    start = time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return 2 * steps / (time.perf_counter() - start)


def vector_rate(scene, backend, num_envs, threads, steps):
    venv = anticipate.VectorEnv(scene, num_envs, backend=backend, threads=threads)
    venv.reset(seed=1)
    actions = np.tile(ACTION, (num_envs, 1))
    start = time.perf_counter()
    for _ in range(steps):
        venv.step(actions)  # NEXT_STEP autoreset: no reset calls from Python
    return num_envs * steps / (time.perf_counter() - start)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", default="paper_arm2dof")
    parser.add_argument("--backend", default="bullet")
    parser.add_argument("--num-envs", type=int, default=8)
    parser.add_argument("--steps", type=int, default=20_000, help="env steps per configuration and round")
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args()
    scene = anticipate.load_scene(args.scene)
    dt = anticipate.Env(scene, backend=args.backend).time_step
    n, per_env = args.num_envs, max(1, args.steps // args.num_envs)
    configs = {
        "C++ Plant::Step (bare)": lambda: anticipate._plant_step_rate(scene, args.backend, dt, args.steps),
        "Env.step, 1 Python thread": lambda: env_rate(scene, args.backend, args.steps),
        "Env.step, 2 Python threads": lambda: python_threads_rate(scene, args.backend, args.steps // 2),
        f"VectorEnv N={n}, threads=1": lambda: vector_rate(scene, args.backend, n, 1, per_env),
        f"VectorEnv N={n}, threads=2": lambda: vector_rate(scene, args.backend, n, 2, per_env),
    }
    rates = {k: [] for k in configs}
    cores = {k: [] for k in configs}  # process CPU seconds per wall second: cores this process got
    load = [os.getloadavg()[0]]
    for _ in range(args.rounds):
        for k, f in configs.items():
            cpu, wall = time.process_time(), time.perf_counter()
            rates[k].append(f())
            cores[k].append((time.process_time() - cpu) / (time.perf_counter() - wall))
        load.append(os.getloadavg()[0])
    med = {k: statistics.median(v) for k, v in rates.items()}
    print(f"# {platform.node()} {platform.processor() or platform.machine()}, Python {platform.python_version()}, "
          f"numpy {np.__version__}; scene {args.scene}, backend {args.backend}, {args.steps} env steps per "
          f"configuration and round, median of {args.rounds} alternating rounds; {os.cpu_count()} cores, "
          f"1-min load average {min(load):.2f}..{max(load):.2f} during the run (shared machine)")
    print(f"{'configuration':30} | {'env steps/s (median)':>20} | {'us/env step':>11} | {'cores used':>10} | "
          "min..max over rounds")
    for k, v in rates.items():
        print(f"{k:30} | {med[k]:20,.0f} | {1e6 / med[k]:11.2f} | {statistics.median(cores[k]):10.2f} | "
              f"{min(v):,.0f}..{max(v):,.0f}")
    one = med["Env.step, 1 Python thread"]
    v1, v2 = med[f"VectorEnv N={n}, threads=1"], med[f"VectorEnv N={n}, threads=2"]
    plant = med["C++ Plant::Step (bare)"]
    print()
    print(f"VectorEnv threads=2 / one Env:           {v2 / one:5.2f}x   (target >= 1.8x)")
    print(f"VectorEnv threads=2 / VectorEnv threads=1: {v2 / v1:5.2f}x")
    print(f"VectorEnv threads=1 / one Env:           {v1 / one:5.2f}x")
    print(f"2 Python threads / one Env:              {med['Env.step, 2 Python threads'] / one:5.2f}x")
    print(f"per-env-step cost, VectorEnv threads=1 / Plant::Step: {plant / v1:5.2f}x   (target <= 1.2x)")
    print(f"per-step cost, Env.step / Plant::Step:                {plant / one:5.2f}x")


if __name__ == "__main__":
    main()
