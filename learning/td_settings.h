#pragma once
// Continuous-time TD's settings (Doya 2000: the clock, the discount, the step size,
// the control cost); read by learning/td_learner.cpp, the value function's LQR prior
// and the rollouts.
#include "learning/setting.h"

namespace anticipate::learning {

struct TdSettings {
  double time_step = 0.01;
  double tau = 5.0;
  double eta = 0.02;
  double nu = 0.01;
  // Doya's (2000) exploration of the value-gradient policy: low-pass filtered Gaussian
  // noise n(t) (tau_n dn/dt = -n + white noise, unit variance at rest) added inside
  // Eq. 7's saturation, u = u_max s(B' dV/dx / nu + sigma n(t)), in learning trials
  // only; greedy rollouts and the execution never explore.
  struct Exploration {
    double sigma = 0.0;           // 0: off
    double time_constant = 0.5;   // tau_n, s
    template <class V>
    void Serialize(V& v) {
      v.Visit("sigma", sigma, "learning trials explore: noise sigma n(t) inside Eq. 7's saturation (u = u_max s(B'dV/dx / nu + sigma n)), n low-pass filtered Gaussian noise of unit variance (Doya 2000); 0: no exploration (greedy rollouts and the execution never explore)", "exploration_sigma");
      v.Visit("time_constant", time_constant, "tau_n: the exploration noise's low-pass time constant, s", "exploration_time_constant");
    }
  } exploration;

  template <class V>
  void Serialize(V& v) {
    v.Visit("time_step", time_step, "dt: Euler TD step and control step, s", "time_step");
    v.Visit("tau", tau, "discount time constant, s", "tau");
    v.Visit("eta", eta, "learning rate: fraction of the TD error removed per step (Eq. 6 normalised by the squared gradient)", "eta");
    v.Visit("nu", nu, "control cost (Sec. 5)", "nu");
    v.Group("exploration", exploration);
  }
  void Validate() const;  // learning/td_learner.cpp
};

}  // namespace anticipate::learning
