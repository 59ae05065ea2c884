#pragma once
// Checks every approximator (learning/approximator.h) must pass: dV/dx against central
// differences, and V rebuilt from the features dV/dw.
#include <gtest/gtest.h>

#include <cmath>

#include "learning/approximator.h"

namespace anticipate::testing {

using learning::RbfFeatures;
using learning::Vector;

// dV/dx at `x` within 1e-6 (relative) of central differences, in every coordinate.
inline void ExpectGradientMatchesFiniteDifferences(const learning::Approximator& a, const Vector& w, const Vector& x) {
  Vector g;
  a.Evaluate(w, x, &g, nullptr);
  ASSERT_EQ(g.size(), x.size());
  for (int d = 0; d < x.size(); ++d) {
    const double h = 1e-6;
    Vector xp = x, xm = x;
    xp[d] += h;
    xm[d] -= h;
    const double fd = (a.Evaluate(w, xp, nullptr, nullptr) - a.Evaluate(w, xm, nullptr, nullptr)) / (2 * h);
    EXPECT_NEAR(g[d], fd, 1e-6 * (1 + std::abs(fd))) << "coordinate " << d;
  }
}

// sum_k w[index_k] value_k: V again, from the active features.
inline double ValueFromFeatures(const Vector& w, const RbfFeatures& f) {
  double v = 0;
  for (std::size_t k = 0; k < f.index.size(); ++k) v += w[f.index[k]] * f.value[k];
  return v;
}

}  // namespace anticipate::testing
