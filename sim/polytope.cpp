#include "sim/polytope.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace anticipate::sim {

bool Box::Contains(const Vector& x, double tolerance) const {
  return Violation(x) <= tolerance;
}

double Box::Violation(const Vector& x) const {
  double worst = 0.0;
  for (int d = 0; d < Dimension(); ++d) worst = std::max({worst, lo[d] - x[d], x[d] - hi[d]});
  return worst;
}

Vector Box::Clamp(const Vector& x) const { return x.cwiseMax(lo).cwiseMin(hi); }

double LinearConstraint::Violation(const Vector& x) const {
  const double value = a.dot(x);
  const double norm = a.norm();
  return std::max({0.0, lo - value, value - hi}) / (norm > 0 ? norm : 1.0);
}

bool Polytope::Contains(const Vector& x, double tolerance) const {
  return Violation(x) <= tolerance;
}

double Polytope::Violation(const Vector& x) const {
  double worst = box.Violation(x);
  for (const auto& c : constraints) worst = std::max(worst, c.Violation(x));
  return worst;
}

namespace {

double Uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// The interval of t for which origin + basis*(w + t*dir) stays in the set.
void Chord(const Polytope& set, const Vector& x, const Vector& step, double& tmin, double& tmax) {
  tmin = -std::numeric_limits<double>::infinity();
  tmax = std::numeric_limits<double>::infinity();
  auto clip = [&](double value, double rate, double lo, double hi) {
    if (std::abs(rate) < 1e-15) return;
    double t0 = (lo - value) / rate, t1 = (hi - value) / rate;
    if (t0 > t1) std::swap(t0, t1);
    tmin = std::max(tmin, t0);
    tmax = std::min(tmax, t1);
  };
  for (int d = 0; d < x.size(); ++d) clip(x[d], step[d], set.box.lo[d], set.box.hi[d]);
  for (const auto& c : set.constraints) clip(c.a.dot(x), c.a.dot(step), c.lo, c.hi);
}

// Interval bound propagation: shrinks the box to what every constraint allows, so
// that rejection sampling accepts thin guards often enough.
Box Tighten(const Polytope& set) {
  Box box = set.box;
  for (int round = 0; round < 4; ++round) {
    for (const auto& c : set.constraints) {
      for (int d = 0; d < box.Dimension(); ++d) {
        if (c.a[d] == 0) continue;
        double rest_lo = 0, rest_hi = 0;  // range of a.x without the term of d
        for (int e = 0; e < box.Dimension(); ++e) {
          if (e == d || c.a[e] == 0) continue;
          rest_lo += std::min(c.a[e] * box.lo[e], c.a[e] * box.hi[e]);
          rest_hi += std::max(c.a[e] * box.lo[e], c.a[e] * box.hi[e]);
        }
        double lo = (c.lo - rest_hi) / c.a[d], hi = (c.hi - rest_lo) / c.a[d];
        if (lo > hi) std::swap(lo, hi);
        box.lo[d] = std::max(box.lo[d], lo);
        box.hi[d] = std::min(box.hi[d], hi);
      }
    }
  }
  return box;
}

}  // namespace

std::vector<Vector> SampleUniform(const Polytope& set, const Vector& origin, const Matrix& basis,
                                  int count, Rng& rng) {
  std::vector<Vector> samples;
  if (count <= 0) return samples;
  samples.reserve(count);
  const int k = static_cast<int>(basis.cols());
  if (k == 0) {
    if (set.Contains(origin)) samples.assign(count, origin);
    return samples;
  }
  // Bounding box of w from the (tightened) state box.
  const Box bounds = Tighten(set);
  if ((bounds.lo.array() > bounds.hi.array()).any()) return samples;  // provably empty
  Vector wlo = Vector::Zero(k), whi = Vector::Zero(k);
  for (int i = 0; i < k; ++i) {
    for (int d = 0; d < origin.size(); ++d) {
      const double a = basis(d, i) * (bounds.lo[d] - origin[d]);
      const double b = basis(d, i) * (bounds.hi[d] - origin[d]);
      wlo[i] += std::min(a, b);
      whi[i] += std::max(a, b);
    }
  }
  const long max_tries = 64L * count + 20000;
  Vector w(k);
  for (long tries = 0; tries < max_tries && static_cast<int>(samples.size()) < count; ++tries) {
    for (int i = 0; i < k; ++i) w[i] = Uniform(rng, wlo[i], whi[i]);
    Vector x = origin + basis * w;
    if (set.Contains(x)) samples.push_back(std::move(x));
  }
  if (samples.empty() && origin.isZero() && basis.isIdentity()) {
    // Several thin slabs over different coordinates (a grasp in three coordinates) are
    // seldom all met by a uniform box point: draw one coordinate at a time instead,
    // each within what the constraints allow given those drawn, to seed hit-and-run.
    for (int attempt = 0; attempt < 16 && samples.empty(); ++attempt) {
      Polytope fixed = set;
      fixed.box = bounds;
      for (int d = 0; d < k; ++d) {
        fixed.box = Tighten(fixed);
        if (fixed.box.lo[d] > fixed.box.hi[d]) break;
        fixed.box.lo[d] = fixed.box.hi[d] = Uniform(rng, fixed.box.lo[d], fixed.box.hi[d]);
      }
      if (set.Contains(fixed.box.lo, 1e-12)) samples.push_back(fixed.box.lo);
    }
  }
  if (samples.empty() || static_cast<int>(samples.size()) == count) return samples;

  // Hit-and-run: a random direction in w, a uniform point on the chord through x.
  std::normal_distribution<double> normal(0.0, 1.0);
  const std::size_t seeds = samples.size();
  constexpr int kThinning = 4;
  Vector x = samples[0];
  const long max_steps = 16L * kThinning * count;
  for (long step = 0; static_cast<int>(samples.size()) < count && step < max_steps; ++step) {
    if (step % 64 == 0) x = samples[(step / 64) % seeds];  // restart from another seed point
    for (int i = 0; i < k; ++i) w[i] = normal(rng);
    const Vector direction = basis * w;
    double tmin = 0, tmax = 0;
    Chord(set, x, direction, tmin, tmax);
    if (tmax > tmin) x += Uniform(rng, tmin, tmax) * direction;
    if (step % kThinning == kThinning - 1 && set.Contains(x, 1e-12)) samples.push_back(x);
  }
  return samples;
}

std::vector<Vector> SampleUniform(const Polytope& set, int count, Rng& rng) {
  const int n = set.box.Dimension();
  return SampleUniform(set, Vector::Zero(n), Matrix::Identity(n, n), count, rng);
}

}  // namespace anticipate::sim
