"""Resident memory stays bounded over many episodes and constructions (no leaks of
plants, renderers or arrays across the binding)."""
import numpy as np

import anticipate

PAGE = 4096


def rss_mb():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * PAGE / 2**20


def test_reset_step_cycles_do_not_grow_memory(arm2dof):
    env = anticipate.Env(arm2dof, backend="bullet")
    action = np.array([0.5, 0.5, 1.0])

    def cycles(count):
        for k in range(count):
            env.reset(seed=k)
            env.step(action)

    cycles(500)  # warm up: allocator pools, first-use caches
    before = rss_mb()
    cycles(10_000)
    after = rss_mb()
    print(f"10000 reset/step cycles: RSS {before:.1f} MB -> {after:.1f} MB ({after - before:+.2f} MB)")
    assert after - before < 4.0


def test_env_constructions_do_not_grow_memory(arm2dof):
    def construct(count):
        for _ in range(count):
            env = anticipate.Env(arm2dof, backend="bullet", width=64, height=48)
            env.reset(seed=1)
            env.step(np.zeros(3))
            env.render()  # an OSMesa context per Env, freed with it

    construct(10)
    before = rss_mb()
    construct(100)
    after = rss_mb()
    print(f"100 Env constructions (each reset, step, render): RSS {before:.1f} MB -> {after:.1f} MB ({after - before:+.2f} MB)")
    assert after - before < 8.0
