#pragma once
// Gaussian radial basis functions on a regular grid over a box (paper Sec. 5), with
// the value and its gradient with respect to the state and to the weights. Only the
// centres within `cutoff` sigmas in every dimension are evaluated, and the Gaussians
// factor over dimensions, so one evaluation costs (active centres per dimension)^d.
#include <vector>

#include "sim/polytope.h"

namespace anticipate::learning {

using sim::Matrix;
using sim::Vector;

struct RbfGridConfig {
  int centres = 8;          // per dimension, spread evenly from lo to hi
  double width = 1.0;       // sigma in units of the centre spacing
  double cutoff = 3.0;      // centres farther than cutoff * sigma (per dimension) are skipped
  bool normalised = true;   // divide by the sum of the (evaluated) Gaussians
};

// Sparse dV/dw at one state: weights `index[k]` with feature `value[k]`.
struct RbfFeatures {
  std::vector<int> index;
  std::vector<double> value;
};

class RbfNetwork {
 public:
  // The grid covers `box` restricted to the state coordinates in `dims` (indices into
  // the full state); the other coordinates do not enter. Throws on a degenerate box.
  RbfNetwork(const sim::Box& box, std::vector<int> dims, const RbfGridConfig& config);

  int Size() const { return size_; }
  const std::vector<int>& dims() const { return dims_; }

  // V(x) = sum_k w_k phi_k(x). Writes dV/dx (full state dimension) into `gradient`
  // and the active features into `features` where they are not null. Safe to call
  // from several threads at once: its scratch is per call (on the stack up to
  // 16 dimensions and 256 centres in all, on the heap beyond).
  double Evaluate(const Vector& weights, const Vector& x, Vector* gradient, RbfFeatures* features) const;

 private:
  std::vector<int> dims_;
  RbfGridConfig config_;
  std::vector<double> lo_, spacing_, sigma_;
  std::vector<int> stride_;
  int size_ = 1;
};

}  // namespace anticipate::learning
