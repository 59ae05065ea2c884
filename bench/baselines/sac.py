"""SAC (twin Q with target networks, automatic entropy temperature) with a
tanh-squashed Gaussian policy on the flat task (docs/baselines.md).

One FlatEnv; uniform random actions for the first `start_decisions` decisions, then
`updates_per_decision` gradient steps after every decision from a uniform replay
buffer. Targets: r + gamma (1 - terminated) (min Q'(s', a') - alpha log pi(a'|s')),
truncation at the Env's time limit is not terminal. The temperature alpha is learnt
towards the target entropy -dim(A).
"""
import math
from dataclasses import asdict, dataclass

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

from common import Run, mlp, seed_everything
from flat import FlatEnv

LOG_STD_MIN, LOG_STD_MAX = -5.0, 2.0


@dataclass
class SACConfig:
    hidden: int = 128
    batch: int = 128
    lr: float = 3e-4
    polyak: float = 0.005
    start_decisions: int = 2500      # 10,000 samples at repeat 4
    updates_per_decision: int = 1
    init_alpha: float = 1.0
    action_repeat: int = 4


class Actor(nn.Module):
    def __init__(self, obs_dim, act_dim, hidden):
        super().__init__()
        self.body = mlp(obs_dim, 2 * act_dim, hidden, activation=nn.ReLU)
        self.act_dim = act_dim

    def forward(self, obs):
        mean, log_std = self.body(obs).split(self.act_dim, dim=-1)
        return mean, log_std.clamp(LOG_STD_MIN, LOG_STD_MAX)

    def sample(self, obs):
        """A reparameterised tanh-squashed sample and its log-probability."""
        mean, log_std = self(obs)
        eps = torch.randn_like(mean)
        u = mean + log_std.exp() * eps
        logp = (-0.5 * eps * eps - log_std).sum(-1) - 0.5 * math.log(2.0 * math.pi) * self.act_dim
        # log |d tanh(u)/du| = 2 (log 2 - u - softplus(-2u)), stable for large |u|
        logp = logp - (2.0 * (math.log(2.0) - u - F.softplus(-2.0 * u))).sum(-1)
        return torch.tanh(u), logp


class TwinQ(nn.Module):
    """Q1 and Q2: two independent 2-hidden-layer ReLU MLPs on (obs, action), evaluated
    together as batched matrix products (one weight tensor per layer with a leading
    dimension of 2; each slice initialised as nn.Linear initialises its weights)."""

    def __init__(self, obs_dim, act_dim, hidden):
        super().__init__()
        inputs = obs_dim + act_dim

        def param(fan_in, *shape):
            bound = 1.0 / math.sqrt(fan_in)
            return nn.Parameter(torch.empty(2, *shape).uniform_(-bound, bound))

        self.w1, self.b1 = param(inputs, inputs, hidden), param(inputs, 1, hidden)
        self.w2, self.b2 = param(hidden, hidden, hidden), param(hidden, 1, hidden)
        self.w3, self.b3 = param(hidden, hidden, 1), param(hidden, 1, 1)

    def forward(self, obs, act):
        x = torch.cat([obs, act], dim=-1).unsqueeze(0).expand(2, -1, -1)
        x = F.relu(torch.baddbmm(self.b1, x, self.w1))
        x = F.relu(torch.baddbmm(self.b2, x, self.w2))
        return torch.baddbmm(self.b3, x, self.w3).squeeze(-1)  # (2, batch)


def train_sac(env_id, backend="analytic", seed=1, budget=500_000, eval_every=25_000, cfg=None, config="default",
              log=None, trace=None):
    """Trains SAC on `env_id` for `budget` env samples (control steps). Returns (result,
    curve). `trace`, if given, gets the first 64 decisions' (action, reward) pairs."""
    cfg = cfg or SACConfig()
    rng = seed_everything(seed)
    env = FlatEnv(env_id, backend, cfg.action_repeat, config)
    run = Run("sac", env_id, backend, seed, budget, eval_every, cfg.action_repeat, config, asdict(cfg), log)
    gamma = run.gamma
    od, ad = env.obs_dim, env.act_dim
    actor = Actor(od, ad, cfg.hidden)
    critic = TwinQ(od, ad, cfg.hidden)
    target = TwinQ(od, ad, cfg.hidden)
    target.load_state_dict(critic.state_dict())
    for p in target.parameters():
        p.requires_grad_(False)
    log_alpha = torch.tensor(math.log(cfg.init_alpha), requires_grad=True)
    target_entropy = -float(ad)
    opt_actor = torch.optim.Adam(actor.parameters(), lr=cfg.lr, foreach=True)
    opt_critic = torch.optim.Adam(critic.parameters(), lr=cfg.lr, foreach=True)
    critic_params = list(critic.parameters())
    target_params = list(target.parameters())
    opt_alpha = torch.optim.Adam([log_alpha], lr=cfg.lr)

    capacity = budget + 1  # a decision takes 1..action_repeat samples: at most `budget` decisions (+ the last)
    buf_obs = np.zeros((capacity, od), np.float32)
    buf_act = np.zeros((capacity, ad), np.float32)
    buf_rew = np.zeros(capacity, np.float32)
    buf_next = np.zeros((capacity, od), np.float32)
    buf_term = np.zeros(capacity, np.float32)
    size = 0

    def act(o):
        with torch.no_grad():
            mean, _ = actor(torch.as_tensor(o).unsqueeze(0))
            return torch.tanh(mean)[0].numpy()

    sums = {"critic_loss": 0.0, "actor_loss": 0.0, "alpha": 0.0, "entropy": 0.0}
    count = 0
    obs = env.reset(seed=int(rng.integers(2**31)))
    run.maybe_evaluate(0, act)
    decisions = 0
    while env.samples < budget:
        if decisions < cfg.start_decisions:
            a = rng.uniform(-1.0, 1.0, ad).astype(np.float32)
        else:
            with torch.no_grad():
                a, _ = actor.sample(torch.as_tensor(obs).unsqueeze(0))
            a = a[0].numpy()
        o2, r, term, trunc, info = env.step(a)
        decisions += 1
        if trace is not None and len(trace) < 64:
            trace.append((a.astype(np.float64).tolist(), float(r)))
        buf_obs[size], buf_act[size], buf_rew[size], buf_next[size], buf_term[size] = obs, a, r, o2, float(term)
        size += 1
        if term or trunc:
            run.episode_end(info, env.samples)
            obs = env.reset(seed=int(rng.integers(2**31)))
        else:
            obs = o2
        if decisions >= cfg.start_decisions:
            for _ in range(cfg.updates_per_decision):
                idx = torch.as_tensor(rng.integers(0, size, cfg.batch))
                o_b = torch.as_tensor(buf_obs)[idx]
                a_b = torch.as_tensor(buf_act)[idx]
                r_b = torch.as_tensor(buf_rew)[idx]
                n_b = torch.as_tensor(buf_next)[idx]
                t_b = torch.as_tensor(buf_term)[idx]
                alpha = log_alpha.exp().detach()
                with torch.no_grad():
                    a2, logp2 = actor.sample(n_b)
                    y = r_b + gamma * (1.0 - t_b) * (target(n_b, a2).min(0).values - alpha * logp2)
                # 0.5 (mean (Q1 - y)^2 + mean (Q2 - y)^2)
                critic_loss = (critic(o_b, a_b) - y).pow(2).mean()
                opt_critic.zero_grad()
                critic_loss.backward()
                opt_critic.step()
                a_new, logp = actor.sample(o_b)
                for p in critic_params:
                    p.requires_grad_(False)
                q_new = critic(o_b, a_new).min(0).values
                for p in critic_params:
                    p.requires_grad_(True)
                actor_loss = (alpha * logp - q_new).mean()
                opt_actor.zero_grad()
                actor_loss.backward()
                opt_actor.step()
                alpha_loss = -(log_alpha * (logp.detach() + target_entropy)).mean()
                opt_alpha.zero_grad()
                alpha_loss.backward()
                opt_alpha.step()
                with torch.no_grad():
                    torch._foreach_mul_(target_params, 1.0 - cfg.polyak)
                    torch._foreach_add_(target_params, critic_params, alpha=cfg.polyak)
                    sums["critic_loss"] += float(critic_loss)
                    sums["actor_loss"] += float(actor_loss)
                    sums["alpha"] += float(alpha)
                    sums["entropy"] += float(-logp.mean())
                count += 1
        if env.samples >= run.next_eval:
            if count:
                run.stats = {k: v / count for k, v in sums.items()}
                sums = {k: 0.0 for k in sums}
                count = 0
            run.maybe_evaluate(env.samples, act)
    if not run.curve or run.curve[-1]["samples"] != env.samples:
        if count:
            run.stats = {k: v / count for k, v in sums.items()}
        run.maybe_evaluate(env.samples, act, force=True)
    return run.result(env.samples), run.curve
