#pragma once
// The simulated-time budget of one run (Alg. 3's stop on experience): seconds of
// simulated experience still to spend, shared by the Run and every subtask trainer it
// starts, which charge each trial and rollout to it as they go.

#include "learning/setting.h"

namespace anticipate::learning {

// Alg. 3's budget: when the Run stops iterating the layers.
struct BudgetSettings {
  int max_iterations = 40;
  double max_sim_seconds = 2e4;

  template <class V>
  void Serialize(V& v) {
    v.Visit("max_iterations", max_iterations, "higher-layer iterations at most (Alg. 3)", "max_iterations");
    v.Visit("max_sim_seconds", max_sim_seconds, "s of simulated experience at most (Alg. 3)", "max_sim_seconds");
  }
  void Validate() const;  // learning/run.cpp
};

class SimBudget {
 public:
  explicit SimBudget(double seconds) : total_(seconds), left_(seconds) {}
  double left() const { return left_; }      // s; <= 0 once spent
  double spent() const { return total_ - left_; }  // s
  bool Spent() const { return left_ <= 0; }
  void Charge(double seconds) { left_ -= seconds; }

 private:
  double total_;
  double left_;
};

}  // namespace anticipate::learning
