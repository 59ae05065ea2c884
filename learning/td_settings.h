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

  template <class V>
  void Serialize(V& v) {
    v.Visit("time_step", time_step, "dt: Euler TD step and control step, s", "time_step");
    v.Visit("tau", tau, "discount time constant, s", "tau");
    v.Visit("eta", eta, "learning rate: fraction of the TD error removed per step (Eq. 6 normalised by the squared gradient)", "eta");
    v.Visit("nu", nu, "control cost (Sec. 5)", "nu");
  }
  void Validate() const;  // learning/td_learner.cpp
};

}  // namespace anticipate::learning
