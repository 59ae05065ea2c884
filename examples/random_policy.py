#!/usr/bin/env python3
"""Random actions on a family instance, frames saved as PNG.

    PYTHONPATH=build/python /usr/bin/python3 examples/random_policy.py [relocate2dof:test:3] [--out out/random] [--steps 240]

Every step's action is drawn from env.action_space (seeded), so about one step in
T+1 asks for no transition and the rest ask for one, taken only where its guard holds.
A frame is written every 4th step (30 fps of the 1/120 s control step).
"""
import argparse
import os

import numpy as np

import anticipate


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scene", nargs="?", default="relocate2dof:test:3", help="scene file, name or NAME:SPLIT:K")
    parser.add_argument("--out", default="out/random_policy", help="folder for frame_000000.png ...")
    parser.add_argument("--steps", type=int, default=240, help="steps in all, over as many episodes as it takes")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--backend", default="bullet", choices=anticipate.backends())
    args = parser.parse_args()
    if args.steps < 1:
        parser.error(f"--steps must be >= 1, got {args.steps}")

    env = anticipate.Env(args.scene, backend=args.backend, render_mode="rgb_array", random_start=True,
                         width=320, height=240, seed=args.seed)
    env.action_space.seed(args.seed)
    os.makedirs(args.out, exist_ok=True)
    obs, _ = env.reset(seed=args.seed)
    episodes, frames, total, transitions = 1, 0, 0.0, 0
    for k in range(args.steps):
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        total += reward
        transitions += info["transition"] >= 0
        if k % 4 == 0:
            anticipate.write_png(os.path.join(args.out, f"frame_{frames:06d}.png"), env.render())
            frames += 1
        if terminated or truncated:
            obs, _ = env.reset()
            episodes += 1
    print(f"{env.scene.path}: {args.steps} steps in {episodes} episodes, {transitions} transitions taken, "
          f"return {total:.4f}, {frames} frames in {args.out}")
    print("last observation:", {"x": np.round(obs["x"], 4).tolist(), "location": obs["location"]})


if __name__ == "__main__":
    main()
