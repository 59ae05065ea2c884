"""PPO (clipped surrogate, GAE) with a Gaussian policy on the flat task (docs/baselines.md).

`envs` FlatEnvs are stepped in turn for `horizon` decisions each; the policy's
Gaussian sample is clipped to [-1, 1] by the FlatEnv (its log-probability is the
unclipped sample's); the critic predicts the discounted return times (1 - gamma), so
its targets are O(1) whatever the horizon. Truncation at the Env's time limit
bootstraps from the critic's value of the last observation; success and leaving the
invariant do not.
"""
from dataclasses import asdict, dataclass

import numpy as np
import torch
import torch.nn as nn

from common import Run, mlp, seed_everything
from flat import FlatEnv


@dataclass
class PPOConfig:
    envs: int = 8
    horizon: int = 256        # decisions per env per update: 2048 decisions, 8192 samples at repeat 4
    epochs: int = 10
    minibatch: int = 512
    lr: float = 3e-4
    clip: float = 0.2
    lam: float = 0.95
    vf_coef: float = 0.5
    ent_coef: float = 0.0
    max_grad_norm: float = 0.5
    hidden: int = 64
    log_std_init: float = -0.5
    action_repeat: int = 4


class ActorCritic(nn.Module):
    def __init__(self, obs_dim, act_dim, cfg):
        super().__init__()
        self.actor = mlp(obs_dim, act_dim, cfg.hidden)
        self.critic = mlp(obs_dim, 1, cfg.hidden)
        self.log_std = nn.Parameter(torch.full((act_dim,), float(cfg.log_std_init)))

    def dist(self, obs):
        return torch.distributions.Normal(self.actor(obs), self.log_std.exp())

    def value(self, obs):
        return self.critic(obs).squeeze(-1)


def train_ppo(env_id, backend="analytic", seed=1, budget=500_000, eval_every=25_000, cfg=None, config="default",
              log=None, trace=None):
    """Trains PPO on `env_id` for `budget` env samples (control steps; the last rollout
    may go over by less than one rollout). Returns (result, curve). `trace`, if given, is
    a list that gets the first rollout's (action, reward) pairs of env 0 (the
    determinism test)."""
    cfg = cfg or PPOConfig()
    rng = seed_everything(seed)
    envs = [FlatEnv(env_id, backend, cfg.action_repeat, config) for _ in range(cfg.envs)]
    run = Run("ppo", env_id, backend, seed, budget, eval_every, cfg.action_repeat, config, asdict(cfg), log)
    gamma = run.gamma
    scale = 1.0 - gamma
    net = ActorCritic(envs[0].obs_dim, envs[0].act_dim, cfg)
    opt = torch.optim.Adam(net.parameters(), lr=cfg.lr, eps=1e-5)
    obs = np.stack([e.reset(seed=int(rng.integers(2**31))) for e in envs])

    def act(o):
        with torch.no_grad():
            return net.actor(torch.as_tensor(o).unsqueeze(0))[0].numpy()

    def samples():
        return sum(e.samples for e in envs)

    H, N = cfg.horizon, cfg.envs
    run.maybe_evaluate(0, act)
    while samples() < budget:
        b_obs = np.zeros((H, N, envs[0].obs_dim), np.float32)
        b_act = np.zeros((H, N, envs[0].act_dim), np.float32)
        b_logp = np.zeros((H, N), np.float32)
        b_rew = np.zeros((H, N), np.float64)
        b_done = np.zeros((H, N), np.float64)
        b_val = np.zeros((H + 1, N), np.float64)
        for t in range(H):
            with torch.no_grad():
                o = torch.as_tensor(obs)
                d = net.dist(o)
                a = d.sample()
                b_logp[t] = d.log_prob(a).sum(-1).numpy()
                b_val[t] = net.value(o).numpy() / scale
            a = a.numpy()
            b_obs[t] = obs
            b_act[t] = a
            for i, e in enumerate(envs):
                o2, r, term, trunc, info = e.step(a[i])
                if trace is not None and i == 0 and len(trace) < 64:
                    trace.append((a[i].astype(np.float64).tolist(), float(r)))
                if trunc and not term:
                    with torch.no_grad():
                        r += gamma * float(net.value(torch.as_tensor(o2).unsqueeze(0))[0]) / scale
                b_rew[t, i] = r
                if term or trunc:
                    b_done[t, i] = 1.0
                    run.episode_end(info, samples())
                    o2 = e.reset(seed=int(rng.integers(2**31)))
                obs[i] = o2
        with torch.no_grad():
            b_val[H] = net.value(torch.as_tensor(obs)).numpy() / scale
        adv = np.zeros((H, N))
        last = np.zeros(N)
        for t in reversed(range(H)):
            nonterminal = 1.0 - b_done[t]
            delta = b_rew[t] + gamma * b_val[t + 1] * nonterminal - b_val[t]
            last = delta + gamma * cfg.lam * nonterminal * last
            adv[t] = last
        ret = (adv + b_val[:H]) * scale
        f_obs = torch.as_tensor(b_obs.reshape(H * N, -1))
        f_act = torch.as_tensor(b_act.reshape(H * N, -1))
        f_logp = torch.as_tensor(b_logp.reshape(-1))
        f_adv = torch.as_tensor(adv.reshape(-1), dtype=torch.float32)
        f_ret = torch.as_tensor(ret.reshape(-1), dtype=torch.float32)
        sums = {"policy_loss": 0.0, "value_loss": 0.0, "entropy": 0.0, "approx_kl": 0.0}
        count = 0
        for _ in range(cfg.epochs):
            perm = torch.randperm(H * N)
            for start in range(0, H * N, cfg.minibatch):
                idx = perm[start:start + cfg.minibatch]
                d = net.dist(f_obs[idx])
                logp = d.log_prob(f_act[idx]).sum(-1)
                ratio = (logp - f_logp[idx]).exp()
                a_mb = f_adv[idx]
                a_mb = (a_mb - a_mb.mean()) / (a_mb.std() + 1e-8)
                pl = -torch.min(ratio * a_mb, ratio.clamp(1 - cfg.clip, 1 + cfg.clip) * a_mb).mean()
                vl = 0.5 * (net.value(f_obs[idx]) - f_ret[idx]).pow(2).mean()
                ent = d.entropy().sum(-1).mean()
                loss = pl + cfg.vf_coef * vl - cfg.ent_coef * ent
                opt.zero_grad()
                loss.backward()
                nn.utils.clip_grad_norm_(net.parameters(), cfg.max_grad_norm)
                opt.step()
                with torch.no_grad():
                    sums["policy_loss"] += float(pl)
                    sums["value_loss"] += float(vl)
                    sums["entropy"] += float(ent)
                    sums["approx_kl"] += float((f_logp[idx] - logp).mean())
                count += 1
        run.stats = {k: v / count for k, v in sums.items()}
        run.maybe_evaluate(samples(), act)
    total = samples()
    if not run.curve or run.curve[-1]["samples"] != total:
        run.maybe_evaluate(total, act, force=True)
    return run.result(total), run.curve
