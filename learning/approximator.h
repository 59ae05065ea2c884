#pragma once
// What a value function's learned part is made of: V(x) = sum_k w_k phi_k(x), linear
// in the weights w, with dV/dx for the value-gradient policy (Eq. 7) and the active
// features phi_k(x) = dV/dw_k for the TD rule (Eq. 6). The weights live with the
// caller (learning/value_function.h); an approximator is immutable once made, so
// copies of a value function (a batch's trials) share it.
//
// Two ship (settings: value.approximator): the paper's grid of Gaussians
// (learning/rbf.h, cost (active centres per dimension)^d per evaluation) and random
// Fourier features (learning/random_features.h, cost features x d), whose cost does
// not grow exponentially with the state dimension. With value.rbf.budget_coarse the
// grid is two summed (RbfSum: a coarse one beside a finer one). `auto` picks per
// location: the grid where it has at most value.auto.grid_limit Gaussians, the
// features beyond.
#include <vector>

#include "sim/polytope.h"

namespace anticipate::learning {

using sim::Matrix;
using sim::Vector;

// Sparse dV/dw at one state: weights `index[k]` with feature `value[k]`.
struct RbfFeatures {
  std::vector<int> index;
  std::vector<double> value;
};

class Approximator {
 public:
  virtual ~Approximator() = default;
  virtual int Size() const = 0;  // number of weights
  // Each feature is non-zero only near its centre (the grid of Gaussians), so a weight
  // changes V near one state; false for features that span the whole invariant (random
  // Fourier features).
  virtual bool Local() const = 0;
  // V(x) = sum_k w_k phi_k(x) for weights `w` (Size() of them) at state `x` (the full
  // state, in its units). Writes dV/dx (full state dimension) into `gradient` and the
  // active features into `features` where they are not null. Safe to call from
  // several threads at once.
  virtual double Evaluate(const Vector& w, const Vector& x, Vector* gradient, RbfFeatures* features) const = 0;
};

}  // namespace anticipate::learning
