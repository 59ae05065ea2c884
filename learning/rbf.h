#pragma once
// Gaussian radial basis functions on a regular grid over a box (paper Sec. 5), with
// the value and its gradient with respect to the state and to the weights. Only the
// centres within `cutoff` sigmas in every dimension are evaluated, and the Gaussians
// factor over dimensions, so one evaluation costs (active centres per dimension)^d.
#include <memory>
#include <vector>

#include "learning/approximator.h"

namespace anticipate::learning {

struct RbfGridConfig {
  int centres = 8;          // per dimension, spread evenly from lo to hi
  double width = 1.0;       // sigma in units of the centre spacing
  double cutoff = 3.0;      // centres farther than cutoff * sigma (per dimension) are skipped
  bool normalised = true;   // divide by the sum of the (evaluated) Gaussians
};

class RbfNetwork : public Approximator {
 public:
  // The grid covers `box` restricted to the state coordinates in `dims` (indices into
  // the full state); the other coordinates do not enter. Throws on a degenerate box.
  RbfNetwork(const sim::Box& box, std::vector<int> dims, const RbfGridConfig& config);

  int Size() const override { return size_; }
  bool Local() const override { return true; }
  const std::vector<int>& dims() const { return dims_; }

  // V(x) = sum_k w_k phi_k(x). Writes dV/dx (full state dimension) into `gradient`
  // and the active features into `features` where they are not null. Safe to call
  // from several threads at once: its scratch is per call (on the stack up to
  // 16 dimensions and 256 centres in all, on the heap beyond).
  double Evaluate(const Vector& weights, const Vector& x, Vector* gradient, RbfFeatures* features) const override;
  // The same with this grid's weights at w[0..Size()) and the features' indices
  // shifted by `offset`: one grid of several summed (RbfSum).
  double EvaluateAt(const double* w, const Vector& x, Vector* gradient, RbfFeatures* features, int offset) const;

  // A grid of its own per dimension: dims[i] has count[i] centres from lo[i] at
  // `spacing[i]` (state units); config.centres is not used. Throws on a count outside
  // 2..kMaxCentres or a spacing that is not positive.
  RbfNetwork(std::vector<int> dims, std::vector<double> lo, std::vector<double> spacing, std::vector<int> count,
             const RbfGridConfig& config);
  static constexpr int kMaxCentres = 64;

  // `base` with the grid's coordinates set to those of centre k (0 <= k < Size()).
  Vector CentrePoint(int k, Vector base) const;
  // The same centres (dimensions, origins, spacings and counts) as `other`.
  bool SameGrid(const RbfNetwork& other) const;

 private:
  std::vector<int> dims_;
  RbfGridConfig config_;
  std::vector<double> lo_, spacing_, sigma_;
  std::vector<int> count_, stride_;
  int size_ = 1;
  int row_ = 1;   // the largest count: the width of Evaluate's per-dimension scratch
  void Finish();  // sigma, strides and size from lo, spacing and count
};

// Grids of Gaussians summed, each with its own weights in turn (a coarse grid that
// generalises beside a fine one that resolves; value.rbf.budget_coarse). Shares them.
class RbfSum : public Approximator {
 public:
  explicit RbfSum(std::vector<std::shared_ptr<const RbfNetwork>> grids);
  int Size() const override { return size_; }
  bool Local() const override { return true; }
  double Evaluate(const Vector& weights, const Vector& x, Vector* gradient, RbfFeatures* features) const override;

 private:
  std::vector<std::shared_ptr<const RbfNetwork>> grids_;
  int size_ = 0;
};

}  // namespace anticipate::learning
