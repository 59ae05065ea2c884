#include "learning/random_features.h"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace anticipate::learning {

RandomFeatures::RandomFeatures(const sim::Box& box, std::vector<int> dims, int count, double length_scale,
                               std::uint64_t seed)
    : dims_(std::move(dims)), count_(count) {
  if (count < 1) throw std::invalid_argument("RandomFeatures: at least 1 feature");
  if (!(length_scale > 0) || !std::isfinite(length_scale))
    throw std::invalid_argument("RandomFeatures: the length scale must be positive and finite");
  const int d = static_cast<int>(dims_.size());
  lo_.resize(d);
  inv_extent_.resize(d);
  for (int i = 0; i < d; ++i) {
    const int k = dims_[i];
    if (k < 0 || k >= box.Dimension() || !(box.hi[k] > box.lo[k]) || !std::isfinite(box.hi[k] - box.lo[k]))
      throw std::invalid_argument("RandomFeatures: degenerate box");
    lo_[i] = box.lo[k];
    inv_extent_[i] = 1.0 / (box.hi[k] - box.lo[k]);
  }
  // Drawn in a fixed order (feature by feature, coordinates then phase) from one
  // generator: std::normal_distribution's and std::uniform_real_distribution's output
  // for a given engine state is the same on every run of one build.
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0 / length_scale);
  std::uniform_real_distribution<double> uniform(0.0, 2.0 * std::numbers::pi);
  omega_.resize(count, d);
  phase_.resize(count);
  for (int k = 0; k < count; ++k) {
    for (int i = 0; i < d; ++i) omega_(k, i) = normal(rng);
    phase_[k] = uniform(rng);
  }
  amplitude_ = std::sqrt(2.0 / count);
}

double RandomFeatures::Evaluate(const Vector& w, const Vector& x, Vector* gradient, RbfFeatures* features) const {
  const int d = static_cast<int>(dims_.size());
  Vector z(d);
  for (int i = 0; i < d; ++i) z[i] = (x[dims_[i]] - lo_[i]) * inv_extent_[i];
  const Vector angle = omega_ * z + phase_;
  const Eigen::ArrayXd c = amplitude_ * angle.array().cos();
  const double value = w.head(count_).dot(c.matrix()) + w[count_];  // the last weight is the bias's
  Vector dz;
  if (gradient) dz = -(omega_.transpose() * (w.head(count_).array() * angle.array().sin() * amplitude_).matrix());
  if (features) {
    features->index.resize(count_ + 1);
    features->value.resize(count_ + 1);
    for (int k = 0; k < count_; ++k) {
      features->index[k] = k;
      features->value[k] = c[k];
    }
    features->index[count_] = count_;
    features->value[count_] = 1.0;
  }
  if (gradient) {
    gradient->setZero(x.size());
    for (int i = 0; i < d; ++i) (*gradient)[dims_[i]] = dz[i] * inv_extent_[i];
  }
  return value;
}

}  // namespace anticipate::learning
