#pragma once
// The simulated-time budget of one run (Alg. 3's stop on experience): seconds of
// simulated experience still to spend, shared by the Run and every subtask trainer it
// starts, which charge each trial and rollout to it as they go.

namespace anticipate::learning {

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
