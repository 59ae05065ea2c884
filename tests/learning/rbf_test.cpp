#include "learning/rbf.h"

#include <gtest/gtest.h>

namespace anticipate::learning {
namespace {

sim::Box UnitBox(int n) { return {Vector::Zero(n), Vector::Ones(n)}; }

class RbfGradient : public ::testing::TestWithParam<bool> {};

TEST_P(RbfGradient, MatchesFiniteDifferences) {
  const RbfNetwork net(UnitBox(3), {0, 2}, {6, 1.0, 3.0, GetParam()});
  sim::Rng rng(5);
  Vector w = Vector::Random(net.Size());
  const Vector x = (Vector(3) << 0.37, 0.9, 0.61).finished();
  Vector g;
  RbfFeatures f;
  const double v = net.Evaluate(w, x, &g, &f);
  for (int d = 0; d < 3; ++d) {
    const double h = 1e-6;
    Vector xp = x, xm = x;
    xp[d] += h;
    xm[d] -= h;
    const double fd = (net.Evaluate(w, xp, nullptr, nullptr) - net.Evaluate(w, xm, nullptr, nullptr)) / (2 * h);
    EXPECT_NEAR(g[d], fd, 1e-6 * (1 + std::abs(fd))) << "dimension " << d;
  }
  EXPECT_EQ(g[1], 0.0);  // coordinate 1 is not on the grid
  // dV/dw: the features reproduce V, and for normalised Gaussians sum to 1.
  double from_features = 0, sum = 0;
  for (std::size_t k = 0; k < f.index.size(); ++k) {
    from_features += w[f.index[k]] * f.value[k];
    sum += f.value[k];
  }
  EXPECT_NEAR(from_features, v, 1e-12);
  if (GetParam()) {
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(NormalisedOrNot, RbfGradient, ::testing::Bool());

TEST(Rbf, CutOffSkipsFarCentres) {
  const RbfNetwork net(UnitBox(4), {0, 1, 2, 3}, {10, 1.0, 2.0, true});
  EXPECT_EQ(net.Size(), 10000);
  RbfFeatures f;
  net.Evaluate(Vector::Zero(10000), Vector::Constant(4, 0.5), nullptr, &f);
  EXPECT_LE(f.index.size(), 5u * 5u * 5u * 5u);
  EXPECT_GE(f.index.size(), 4u * 4u * 4u * 4u);
}

}  // namespace
}  // namespace anticipate::learning
