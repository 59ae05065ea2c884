#pragma once
// Continuous-time TD's settings (Doya 2000: the clock, the discount, the step size,
// the control cost); read by learning/td_learner.cpp, the value function's LQR prior
// and the rollouts.
#include <string>

#include "learning/setting.h"

namespace anticipate::learning {

struct TdSettings {
  double time_step = 0.01;
  double tau = 5.0;
  double eta = 0.02;
  double nu = 0.01;
  // The state part of the reward l(x, u): quadratic, -|x - x_s|^2 (the paper's
  // example), or distance, -|x - x_s| (Euclidean), whose gradient does not vanish at
  // x_s, so Eq. 7's law stays proportional there instead of stalling where V flattens.
  std::string reward = "quadratic";
  // How a TD step changes the weights (learning/td_update.h): residual_gradient (Eq. 6,
  // the paper) or trace (Doya's (2000) eligibility trace, TD(lambda) in continuous time).
  std::string update = "residual_gradient";
  struct Trace {
    double time_constant = 0.5;  // kappa, s
    double eta = 0.3;            // fraction of the step's error delta dt V takes where the state rests
    template <class V>
    void Serialize(V& v) {
      v.Visit("time_constant", time_constant, "kappa: the eligibility trace's time constant (kappa de/dt = -e + dV/dw), s: how far back along the trajectory a TD error reaches", "trace_time_constant");
      v.Visit("eta", eta, "the trace's step: w += eta delta dt e / |dV/dw|^2 (where the state rests, V moves by eta of the step's error delta dt)", "trace_eta");
    }
  } trace;
  // Doya's (2000) exploration of the value-gradient policy: low-pass filtered Gaussian
  // noise n(t) (tau_n dn/dt = -n + white noise, unit variance at rest) added inside
  // Eq. 7's saturation, u = u_max s(B' dV/dx / nu + sigma n(t)), in learning trials
  // only; greedy rollouts and the execution never explore.
  struct Exploration {
    double sigma = 0.0;           // 0: off
    double time_constant = 0.5;   // tau_n, s
    // Only every other learning trial explores, so that TD also sees the path of the
    // law the greedy rollouts run (under stiction, noise on every trial taught V that
    // a stalled carriage moves on).
    bool alternate = false;
    template <class V>
    void Serialize(V& v) {
      v.Visit("sigma", sigma, "learning trials explore: noise sigma n(t) inside Eq. 7's saturation (u = u_max s(B'dV/dx / nu + sigma n)), n low-pass filtered Gaussian noise of unit variance (Doya 2000); 0: no exploration (greedy rollouts and the execution never explore)", "exploration_sigma");
      v.Visit("time_constant", time_constant, "tau_n: the exploration noise's low-pass time constant, s", "exploration_time_constant");
      v.Visit("alternate", alternate, "only every other learning trial of a subtask explores (the 2nd, 4th, ...: with trainer.random_starts, those from random starts); the others follow Eq. 7 as the greedy rollouts do, so TD also learns the greedy law's own path", "explore_alternate");
    }
  } exploration;

  // What a step that leaves the invariant is worth after it (the trial ends there):
  // stay, the discounted cost of staying at the exit for ever (tau r(x_exit, 0)), or
  // worst, that of staying at the invariant box's corner farthest from x_s, the least the
  // location's reward can give (Doya (2000) ends a cart that leaves its track with a
  // penalty).
  std::string exit = "stay";
  // How Eq. 7 reads df/du: 0, B (Eq. 7 as written); h > 0, what an input held for
  // h x the location's rate time does to the state per second (learning/linear_model.h
  // HeldInputMap). Under a force the input moves a position only through its velocity,
  // so with B alone a V learned from zero, whose slope along the position comes first,
  // drives nothing until its slope along the velocity is learned too. B itself where
  // the inputs move the state directly.
  double input_hold = 0.0;
  // What turns V into an input (Eq. 3): value_gradient (Eq. 7, the paper's law) or
  // gain_actor (learning/gain_actor.h: Eq. 7 times a learned per-input gain, the
  // actor-critic architecture the paper names beside Eq. 7, trained by Doya's (2000)
  // actor rule).
  std::string policy = "value_gradient";
  struct Actor {
    double eta = 1.0;    // the actor's step: w_A += eta delta dt m phi
    double sigma = 0.5;  // exploration of the log-gain, sigma m(t) (m as the exploration noise, unit variance)
    template <class V>
    void Serialize(V& v) {
      v.Visit("eta", eta, "the gain actor's step: per input, w_A += eta delta dt m phi(x), m the log-gain's realised exploration, delta the TD error (Eq. 5), phi V's features", "actor_eta");
      v.Visit("sigma", sigma, "the gain actor's exploration: the log-gain A(x) + sigma m(t), m low-pass filtered Gaussian noise of unit variance (td.exploration.time_constant), on the learning trials that explore (td.exploration.alternate); 0: the actor does not learn", "actor_sigma");
    }
  } actor;

  template <class V>
  void Serialize(V& v) {
    v.Visit("time_step", time_step, "dt: Euler TD step and control step, s", "time_step");
    v.Visit("tau", tau, "discount time constant, s", "tau");
    v.Visit("eta", eta, "learning rate: fraction of the TD error removed per step (Eq. 6 normalised by the squared gradient; td.update = residual_gradient)", "eta");
    v.Visit("nu", nu, "control cost (Sec. 5)", "nu");
    v.Visit("reward", reward, "the state part of the reward: quadratic, -|x - x_s|^2 (the paper's example), or distance, -|x - x_s| (Euclidean: its gradient does not vanish at the subgoal; needs value.model_prior off and value.rbf.layout = invariant)", "reward");
    v.Visit("update", update, "how a TD step changes V's weights: residual_gradient (Eq. 6, the paper) or trace (Doya's (2000) eligibility trace, continuous-time TD(lambda), semi-gradient; learning/td_update.h)", "td_update");
    v.Group("trace", trace, "update", {"trace"});
    v.Group("exploration", exploration);
    v.Visit("exit", exit, "what a step that leaves the invariant is worth after it: stay (the discounted cost of staying at the exit, tau r(x_exit, 0)) or worst (that of staying at the invariant box's corner farthest from x_s, the least the reward can give; where the box is unbounded, stay)", "exit_value");
    v.Visit("input_hold", input_hold, "how Eq. 7 reads df/du: 0, B (the paper); h > 0, (1/h) int_0^h e^{As} ds B, what an input held for h = input_hold x the location's rate time (the least time the inputs at their bounds take to sweep a coordinate that drives another, a velocity under a force, across its invariant range; 0, and Eq. 7 as written, where there is none) does to the state, so V's slope along a position drives a force too; B itself where the inputs move the state directly (A B = 0); needs value.model_prior off (learning/linear_model.h)", "input_hold");
    v.Visit("policy", policy, "what turns V into an input: value_gradient (Eq. 7, the paper's law) or gain_actor (Eq. 7 times a learned per-input gain exp(A(x)), within the bound: an actor-critic, A on V's features from 0, trained by Doya's (2000) actor rule; learning/gain_actor.h; acts where V is a grid of Gaussians, refused with value.approximator = random_features)", "td_policy");
    v.Group("actor", actor, "policy", {"gain_actor"});
  }
  void Validate() const;  // learning/td_learner.cpp
};

}  // namespace anticipate::learning
