#pragma once
// State sets: boxes, and polytopes made of a box and linear constraints
// lo <= a.x <= hi. Invariants are boxes; guards are polytopes.
#include <Eigen/Dense>
#include <random>
#include <vector>

namespace anticipate::sim {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;
using Rng = std::mt19937_64;

// An axis-aligned box [lo, hi], in the units of the state variables.
struct Box {
  Vector lo;
  Vector hi;

  int Dimension() const { return static_cast<int>(lo.size()); }
  bool Contains(const Vector& x, double tolerance = 0.0) const;
  // Largest amount by which one coordinate lies outside the box; 0 inside.
  double Violation(const Vector& x) const;
  Vector Clamp(const Vector& x) const;
  Vector Center() const { return 0.5 * (lo + hi); }
};

// lo <= a.x <= hi.
struct LinearConstraint {
  Vector a;
  double lo = 0;
  double hi = 0;

  // Distance from x to the slab, measured along a (so in state units); 0 inside.
  double Violation(const Vector& x) const;
};

// The intersection of a box and linear constraints.
struct Polytope {
  Box box;
  std::vector<LinearConstraint> constraints;

  bool Contains(const Vector& x, double tolerance = 0.0) const;
  // Largest violation of the box or of one constraint, in state units; 0 inside.
  // It is a lower bound on the Euclidean distance to the set and is 0 exactly on it.
  double Violation(const Vector& x) const;
};

// Draws `count` points uniformly from P ∩ {origin + basis * w}, where `basis` has
// orthonormal columns (pass the identity for all of P). Rejection sampling in the
// bounding box of w; where that accepts too rarely, hit-and-run from the accepted
// points (uniform in the limit) fills the rest. Returns fewer points, possibly none,
// only when no point of the set was found. Deterministic for a given rng state.
std::vector<Vector> SampleUniform(const Polytope& set, const Vector& origin, const Matrix& basis,
                                  int count, Rng& rng);

// Convenience: all of the set.
std::vector<Vector> SampleUniform(const Polytope& set, int count, Rng& rng);

}  // namespace anticipate::sim
