#include "learning/td_update.h"

#include <cmath>
#include <stdexcept>

namespace anticipate::learning {

namespace {

// Eq. 6, the paper's residual gradient: the step's gradient
// g = ((1 - dt/tau) phi(x(t)) - phi(x(t - dt))) / dt, normalised by |g|^2 so that eta
// is the fraction of delta the step removes.
class ResidualGradient final : public TdUpdate {
 public:
  ResidualGradient(const TdSettings& td, int size)
      : eta_(td.eta), dt_(td.time_step), keep_(1.0 - td.time_step / td.tau), acc_(size, 0.0) {}

  void Step(Vector& w, double delta, const RbfFeatures& prev, const RbfFeatures* now) override {
    touched_.clear();
    Add(prev, -1.0 / dt_);
    if (now) Add(*now, keep_ / dt_);
    double norm2 = 0;
    for (int i : touched_) norm2 += acc_[i] * acc_[i];
    if (norm2 > 1e-300) {
      const double step = -eta_ * delta / norm2;
      for (int i : touched_) w[i] += step * acc_[i];
    }
    for (int i : touched_) acc_[i] = 0.0;
  }

 private:
  void Add(const RbfFeatures& f, double scale) {
    for (std::size_t k = 0; k < f.index.size(); ++k) {
      const int i = f.index[k];
      if (acc_[i] == 0.0) touched_.push_back(i);
      acc_[i] += scale * f.value[k];
    }
  }
  double eta_, dt_, keep_;
  std::vector<double> acc_;
  std::vector<int> touched_;
};

// Doya's (2000) TD(lambda) in continuous time: an eligibility trace
// kappa de/dt = -e + phi(x) (here its exact step, e <- d e + (1 - d) phi(x(t - dt)),
// d = exp(-dt/kappa)), and w += eta delta dt e / |phi(x(t - dt))|^2. Normalised so that
// where the state rests, V there moves by eta of the step's error delta dt; where it
// moves, the same change is spread over the states of the last kappa seconds, so a
// subgoal's value reaches back along the trajectory that led to it (semi-gradient:
// the value after the step is the target, not differentiated).
class EligibilityTrace final : public TdUpdate {
 public:
  EligibilityTrace(const TdSettings& td, int size)
      : eta_(td.trace.eta), dt_(td.time_step), decay_(std::exp(-td.time_step / td.trace.time_constant)),
        trace_(size, 0.0), listed_(size, 0) {}

  void Step(Vector& w, double delta, const RbfFeatures& prev, const RbfFeatures* /*now*/) override {
    // Decay and drop what has faded: the trace stays as sparse as the recent path.
    std::size_t kept = 0;
    for (int i : active_) {
      trace_[i] *= decay_;
      if (std::abs(trace_[i]) > kFaded) {
        active_[kept++] = i;
      } else {
        trace_[i] = 0.0;
        listed_[i] = 0;
      }
    }
    active_.resize(kept);
    double norm2 = 0;
    for (std::size_t k = 0; k < prev.index.size(); ++k) {
      const int i = prev.index[k];
      if (!listed_[i]) {
        listed_[i] = 1;
        active_.push_back(i);
      }
      trace_[i] += (1.0 - decay_) * prev.value[k];
      norm2 += prev.value[k] * prev.value[k];
    }
    if (norm2 <= 1e-300) return;
    const double step = eta_ * delta * dt_ / norm2;
    for (int i : active_) w[i] += step * trace_[i];
  }

 private:
  static constexpr double kFaded = 1e-9;
  double eta_, dt_, decay_;
  std::vector<double> trace_;
  std::vector<char> listed_;  // i is in active_
  std::vector<int> active_;
};

}  // namespace

const std::vector<std::string>& TdUpdateNames() {
  static const std::vector<std::string> names = {"residual_gradient", "trace"};
  return names;
}

std::unique_ptr<TdUpdate> MakeTdUpdate(const LearnerConfig& config, int size) {
  if (config.td.update == "residual_gradient") return std::make_unique<ResidualGradient>(config.td, size);
  if (config.td.update == "trace") return std::make_unique<EligibilityTrace>(config.td, size);
  throw std::invalid_argument("td.update: unknown rule " + config.td.update);
}

}  // namespace anticipate::learning
