#!/usr/bin/env python3
"""A 1-D test bed of the paper's lower layer, for reading why TD stalls short of a subgoal.

x' = u on [lo, hi]; reward r = -(x - x_s)^2 - the paper's control cost (nu = 0.01);
normalised Gaussians with sigma = width * spacing (every centre counts: no cut-off);
Eq. 5 TD error with the Euler step, Eq. 6 residual-
gradient update normalised by |d delta/dw|^2 (eta = the fraction removed), Eq. 7
value-gradient law; N trials of P s from x0, then one greedy rollout from x0. V = 0 at
the subgoal (reached within `tol`); leaving [lo, hi] ends a trial with tau * r there.

    /usr/bin/python3 bench/learning/td_testbed.py                # both layouts, 40 random reaches
    /usr/bin/python3 bench/learning/td_testbed.py --layout invariant --centres 16

`--layout invariant` lays the grid over [lo, hi] (paper_literal); `--layout subtask`
over the box from x0 to x_s widened by `--margin` of its span (the paper preset's
reading, learning/value_function.h). docs/deviations.md quotes its figures.
"""
import argparse
import math
import random

import numpy as np


def run(lo, hi, x0, xs, layout="subtask", n=8, width=1.0, margin=0.25, tol=0.01, trials=10, P=10.0,
        dt=1 / 120, tau=5.0, eta=0.02, nu=0.01, umax=1.0):
    if layout == "subtask":
        a, b = min(x0, xs), max(x0, xs)
        m = margin * (b - a)
        c = np.linspace(max(lo, a - m), min(hi, b + m), n)
    else:
        c = np.linspace(lo, hi, n)
    sig = width * (c[1] - c[0])

    def feat(x):
        g = np.exp(-0.5 * ((x - c) / sig) ** 2)
        dg = g * (-(x - c) / sig ** 2)
        s, ds = g.sum(), dg.sum()
        return g / s, (dg * s - g * ds) / s ** 2

    w = np.zeros(n)
    keep = 1 - dt / tau

    def reward(x, u):
        k = math.pi / (2 * umax)
        cost = -nu * math.log(max(math.cos(min(abs(u) * k, math.pi / 2 - 1e-9)), 1e-300)) / k
        return -(x - xs) ** 2 - cost

    def episode(learn):
        x, steps = x0, 0
        while steps * dt < P:
            f, df = feat(x)
            v = w @ f
            u = (2 / math.pi) * umax * math.atan((w @ df) / nu)
            xn = x + u * dt
            steps += 1
            at, left = abs(xn - xs) <= tol, not lo <= xn <= hi
            if learn:
                vn = tau * reward(min(max(xn, lo), hi), 0) if left else 0.0 if at else w @ feat(xn)[0]
                delta = reward(x, u) + (keep * vn - v) / dt
                g = -f / dt if (at or left) else keep * feat(xn)[0] / dt - f / dt
                norm = g @ g
                if norm > 1e-300:
                    w[:] -= eta * delta * g / norm
            x = xn
            if at or left:
                return at, x
        return False, x

    for _ in range(trials):
        episode(True)
    return episode(False)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--layout", choices=["subtask", "invariant", "both"], default="both")
    p.add_argument("--centres", type=int, default=8)
    p.add_argument("--width", type=float, default=1.0)
    p.add_argument("--margin", type=float, default=0.25)
    p.add_argument("--tolerance", type=float, default=0.01)
    p.add_argument("--reaches", type=int, default=40)
    p.add_argument("--seed", type=int, default=1)
    a = p.parse_args()
    for layout in (["subtask", "invariant"] if a.layout == "both" else [a.layout]):
        rnd = random.Random(a.seed)
        reached, misses = 0, []
        for i in range(a.reaches):
            lo, hi = (-math.pi, math.pi) if i % 2 else (0.5, 1.2)  # a rotation, a linear joint
            x0, xs = rnd.uniform(lo, hi), rnd.uniform(lo, hi)
            if abs(x0 - xs) < 0.05:
                xs = min(hi, x0 + 0.1)
            ok, end = run(lo, hi, x0, xs, layout, a.centres, a.width, a.margin, a.tolerance)
            reached += ok
            if not ok:
                misses.append(f"{x0:.2f}->{xs:.2f} ends {end:.3f}")
        print(f"{layout}: {reached}/{a.reaches} reached" + (f"; missed: {', '.join(misses[:6])}" if misses else ""))


if __name__ == "__main__":
    main()
