#pragma once
// Random Fourier features (Rahimi & Recht 2007) over a box: with the box's coordinates
// scaled to [0, 1] (z = (x - lo) / (hi - lo) on the coordinates `dims`),
//   phi_k(z) = sqrt(2 / D) cos(omega_k . z + b_k),  k < D,   phi_D = 1 (a bias),
// omega_k ~ N(0, I / l^2), b_k ~ U[0, 2 pi): a linear model in them approximates a
// Gaussian-kernel regression of length scale l (box units). One evaluation costs
// D x d, however many coordinates there are; the grid of Gaussians (learning/rbf.h)
// costs (active centres per dimension)^d. Every feature is active at every state, so
// a TD step moves every weight.
#include <cstdint>
#include <vector>

#include "learning/approximator.h"

namespace anticipate::learning {

class RandomFeatures : public Approximator {
 public:
  // `count` (D >= 1) features over `box` restricted to `dims` (indices into the full
  // state), of length scale `length_scale` (> 0, in units of the box's extent per
  // coordinate), drawn from an mt19937_64 seeded with `seed`: the same arguments give
  // the same features, bit for bit. Throws std::invalid_argument on a degenerate box,
  // a count below 1 or a length scale that is not positive and finite.
  RandomFeatures(const sim::Box& box, std::vector<int> dims, int count, double length_scale, std::uint64_t seed);

  int Size() const override { return count_ + 1; }
  bool Local() const override { return false; }
  double Evaluate(const Vector& w, const Vector& x, Vector* gradient, RbfFeatures* features) const override;

 private:
  std::vector<int> dims_;
  Vector lo_, inv_extent_;  // per grid coordinate
  Matrix omega_;            // D x d, per unit of z
  Vector phase_;            // D
  int count_;
  double amplitude_;        // sqrt(2 / D)
};

}  // namespace anticipate::learning
