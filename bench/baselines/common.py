"""What PPO and SAC share: seeding, the MLP, the evaluation schedule and the run record."""
import os
import time

import numpy as np
import torch
import torch.nn as nn

from flat import FlatEnv, evaluate


def seed_everything(seed):
    """torch's generator from `seed`, one thread (deterministic on CPU), and the numpy
    Generator every other draw (env reset seeds) comes from."""
    torch.manual_seed(seed)
    torch.set_num_threads(1)
    return np.random.default_rng(seed)


def mlp(inputs, outputs, hidden, activation=nn.Tanh, layers=2):
    mods = []
    width = inputs
    for _ in range(layers):
        mods += [nn.Linear(width, hidden), activation()]
        width = hidden
    mods.append(nn.Linear(width, outputs))
    return nn.Sequential(*mods)


def family_of(env_id):
    return env_id.split(":")[0].split("(")[0]


class Run:
    """The bookkeeping of one training run: the sample count over its training envs,
    evaluations every `eval_every` samples (and at the end), the first success of an
    evaluation and of a training episode, wall and CPU time; `curve` is one dict per
    evaluation, `result()` the run's record."""

    def __init__(self, algo, env_id, backend, seed, budget, eval_every, action_repeat, config, hyper, log=None):
        self.algo = algo
        self.env_id = env_id
        self.backend = backend
        self.seed = seed
        self.budget = int(budget)
        self.eval_every = int(eval_every)
        self.hyper = dict(hyper)
        self.log = log
        self.eval_env = FlatEnv(env_id, backend, action_repeat, config)
        self.gamma = self.eval_env.gamma
        self.next_eval = 0
        self.curve = []
        self.first_success = None        # training samples at the first successful evaluation
        self.first_success_all = None    # the same plus every evaluation sample until then (that one included)
        self.first_train_success = None  # samples at the first training episode that succeeded
        self.train_episodes = 0
        self.train_successes = 0
        self.train_exits = 0
        self.eval_samples = 0
        self.stats = {}
        self.wall0 = time.perf_counter()
        self.cpu0 = time.process_time()

    def episode_end(self, info, samples):
        self.train_episodes += 1
        if info["success"]:
            self.train_successes += 1
            if self.first_train_success is None:
                self.first_train_success = samples
        if info["left_invariant"]:
            self.train_exits += 1

    def maybe_evaluate(self, samples, act, force=False):
        if not force and samples < self.next_eval:
            return
        while self.next_eval <= samples:
            self.next_eval += self.eval_every
        ev = evaluate(self.eval_env, act, seed=self.seed)
        self.eval_samples += ev["samples"]
        if ev["success"] and self.first_success is None:
            self.first_success = samples
            self.first_success_all = samples + self.eval_samples
        row = {"algo": self.algo, "id": self.env_id, "backend": self.backend, "seed": self.seed, "samples": samples,
               "eval_success": ev["success"], "eval_left_invariant": ev["left_invariant"],
               "eval_return": ev["return"], "eval_discounted_return": ev["discounted_return"],
               "eval_min_distance2": ev["min_distance2"], "eval_samples": ev["samples"],
               "solved_so_far": self.first_success is not None,
               "train_episodes": self.train_episodes, "train_successes": self.train_successes,
               "train_exits": self.train_exits,
               "wall_seconds": time.perf_counter() - self.wall0, "cpu_seconds": time.process_time() - self.cpu0}
        row.update(self.stats)
        self.curve.append(row)
        if self.log:
            self.log(row)

    def result(self, samples):
        return {"algo": self.algo, "id": self.env_id, "family": family_of(self.env_id), "backend": self.backend,
                "seed": self.seed, "budget": self.budget, "samples": samples,
                "solved": self.first_success is not None, "first_success_samples": self.first_success,
                "first_success_all_samples": self.first_success_all,
                "first_train_success_samples": self.first_train_success,
                "final_eval_success": bool(self.curve and self.curve[-1]["eval_success"]),
                "evaluations": len(self.curve), "eval_samples": self.eval_samples,
                "train_episodes": self.train_episodes, "train_successes": self.train_successes,
                "train_exits": self.train_exits, "gamma": self.gamma,
                "action_repeat": self.eval_env.action_repeat,
                "wall_seconds": time.perf_counter() - self.wall0, "cpu_seconds": time.process_time() - self.cpu0,
                "hyper": self.hyper, "torch": torch.__version__, "torch_threads": torch.get_num_threads(),
                "host_load": os.getloadavg()[0]}
