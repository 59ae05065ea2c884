#include "learning/gain_actor.h"

#include <algorithm>
#include <cmath>

namespace anticipate::learning {

const std::vector<std::string>& PolicyNames() {
  static const std::vector<std::string> names = {"value_gradient", "gain_actor"};
  return names;
}

bool GainActorOn(const TdSettings& td) { return td.policy == "gain_actor"; }

bool GainActorExplores(const TdSettings& td) { return GainActorOn(td) && td.actor.sigma > 0; }

GainActor::GainActor(const TdSettings& td, int inputs, int features, int offset, bool explore, std::uint64_t seed)
    : eta_(td.actor.eta),
      sigma_(td.actor.sigma),
      dt_(td.time_step),
      hold_(std::exp(-td.time_step / td.exploration.time_constant)),
      fresh_(std::sqrt(1.0 - hold_ * hold_)),
      inputs_(inputs),
      features_(features),
      offset_(offset),
      explore_(explore && GainActorExplores(td)),
      // A stream of its own beside Eq. 7's exploration noise (seeded from the same
      // trial seed), so that turning the actor on leaves that noise as it was.
      rng_(seed ^ 0x9e3779b97f4a7c15ULL),
      noise_(Vector::Zero(inputs)),
      realised_(Vector::Zero(inputs)) {
  if (explore_)
    for (int i = 0; i < inputs_; ++i) noise_[i] = normal_(rng_);  // at rest from the start
}

double GainActor::LogGain(const Vector& weights, const RbfFeatures& phi, int input) const {
  const double* a = weights.data() + offset_ + static_cast<std::ptrdiff_t>(input) * features_;
  double log_gain = 0;
  for (std::size_t k = 0; k < phi.index.size(); ++k)
    if (phi.index[k] < features_) log_gain += a[phi.index[k]] * phi.value[k];
  return log_gain;
}

void GainActor::Apply(const Vector& weights, const RbfFeatures& phi, const Vector& bounds, Vector& u) {
  for (int i = 0; i < inputs_; ++i) {
    const double log_gain = LogGain(weights, phi, i);
    const double tried = log_gain + (explore_ ? sigma_ * noise_[i] : 0.0);
    const double u7 = u[i];
    const auto gained = [&](double g) { return std::clamp(std::exp(std::clamp(g, -50.0, 50.0)) * u7, -bounds[i], bounds[i]); };
    u[i] = gained(tried);
    // What the clamp left of the perturbation, in log-gain units (at most sigma |m|):
    // the rule credits the input the plant got, not the one that was asked for.
    const double greedy = gained(log_gain);
    realised_[i] = explore_ && u[i] != 0 && greedy != 0 ? std::log(u[i] / greedy) : 0.0;
  }
  if (explore_)
    for (int i = 0; i < inputs_; ++i) noise_[i] = hold_ * noise_[i] + fresh_ * normal_(rng_);
}

void GainActor::Learn(Vector& weights, double delta, const RbfFeatures& phi) const {
  if (!explore_ || !(eta_ > 0) || !std::isfinite(delta)) return;
  for (int i = 0; i < inputs_; ++i) {
    const double step = eta_ * delta * dt_ * realised_[i];
    if (step == 0) continue;
    double* a = weights.data() + offset_ + static_cast<std::ptrdiff_t>(i) * features_;
    for (std::size_t k = 0; k < phi.index.size(); ++k)
      if (phi.index[k] < features_) a[phi.index[k]] += step * phi.value[k];
  }
}

}  // namespace anticipate::learning
