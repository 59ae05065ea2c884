#include "learning/rbf.h"

#include "tests/learning/approximator_checks.h"

#include <gtest/gtest.h>

#include <memory>
#include <thread>
#include <vector>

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
  testing::ExpectGradientMatchesFiniteDifferences(net, w, x);
  EXPECT_EQ(g[1], 0.0);  // coordinate 1 is not on the grid
  // dV/dw: the features reproduce V, and for normalised Gaussians sum to 1.
  double sum = 0;
  for (double value : f.value) sum += value;
  EXPECT_NEAR(testing::ValueFromFeatures(w, f), v, 1e-12);
  if (GetParam()) {
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(NormalisedOrNot, RbfGradient, ::testing::Bool());

TEST(RbfSum, IsItsGridsSummedEachOnItsOwnWeights) {
  const auto coarse = std::make_shared<const RbfNetwork>(UnitBox(3), std::vector<int>{0, 2}, RbfGridConfig{4, 1.0, 3.0, true});
  const auto fine = std::make_shared<const RbfNetwork>(UnitBox(3), std::vector<int>{0, 2}, RbfGridConfig{12, 1.0, 3.0, true});
  const RbfSum sum({coarse, fine});
  ASSERT_EQ(sum.Size(), coarse->Size() + fine->Size());
  const Vector w = Vector::LinSpaced(sum.Size(), -1.0, 2.0);
  const Vector w_coarse = w.head(coarse->Size()), w_fine = w.tail(fine->Size());
  const Vector x = (Vector(3) << 0.37, 0.9, 0.61).finished();
  Vector g, g_coarse, g_fine;
  RbfFeatures f;
  const double v = sum.Evaluate(w, x, &g, &f);
  EXPECT_NEAR(v, coarse->Evaluate(w_coarse, x, &g_coarse, nullptr) + fine->Evaluate(w_fine, x, &g_fine, nullptr), 1e-12);
  EXPECT_LT((g - g_coarse - g_fine).norm(), 1e-12);
  testing::ExpectGradientMatchesFiniteDifferences(sum, w, x);
  // The features: the coarse grid's, then the fine one's shifted past the coarse weights.
  EXPECT_NEAR(testing::ValueFromFeatures(w, f), v, 1e-12);
  double coarse_sum = 0, fine_sum = 0;
  for (std::size_t k = 0; k < f.index.size(); ++k) {
    ASSERT_GE(f.index[k], 0);
    ASSERT_LT(f.index[k], sum.Size());
    (f.index[k] < coarse->Size() ? coarse_sum : fine_sum) += f.value[k];
  }
  EXPECT_NEAR(coarse_sum, 1.0, 1e-12);  // each grid normalised on its own
  EXPECT_NEAR(fine_sum, 1.0, 1e-12);
}

TEST(Rbf, CutOffSkipsFarCentres) {
  const RbfNetwork net(UnitBox(4), {0, 1, 2, 3}, {10, 1.0, 2.0, true});
  EXPECT_EQ(net.Size(), 10000);
  RbfFeatures f;
  net.Evaluate(Vector::Zero(10000), Vector::Constant(4, 0.5), nullptr, &f);
  EXPECT_LE(f.index.size(), 5u * 5u * 5u * 5u);
  EXPECT_GE(f.index.size(), 4u * 4u * 4u * 4u);
}

TEST(Rbf, EvaluateIsSafeFromSeveralThreadsAtOnce) {
  // One const network shared by four threads gives what one thread gives, bit for bit.
  const RbfNetwork net(UnitBox(3), {0, 1, 2}, {8, 1.0, 3.0, true});
  const Vector w = Vector::LinSpaced(net.Size(), -1.0, 1.0);
  auto point = [](int i) { return (Vector(3) << (i % 17) / 17.0, (i % 5) / 5.0, (i % 11) / 11.0).finished(); };
  constexpr int kPoints = 2000;
  std::vector<double> serial(kPoints);
  std::vector<Vector> serial_gradient(kPoints);
  for (int i = 0; i < kPoints; ++i) serial[i] = net.Evaluate(w, point(i), &serial_gradient[i], nullptr);
  std::vector<std::vector<double>> values(4, std::vector<double>(kPoints));
  std::vector<std::vector<Vector>> gradients(4, std::vector<Vector>(kPoints));
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      RbfFeatures features;
      for (int i = 0; i < kPoints; ++i) values[t][i] = net.Evaluate(w, point(i), &gradients[t][i], &features);
    });
  for (auto& thread : threads) thread.join();
  for (int t = 0; t < 4; ++t)
    for (int i = 0; i < kPoints; ++i) {
      ASSERT_EQ(values[t][i], serial[i]) << "thread " << t << ", point " << i;
      ASSERT_EQ(gradients[t][i], serial_gradient[i]);
    }
}

TEST(Rbf, ManyDimensionsUseHeapScratchAndStayConsistent) {
  // 17 dimensions exceed the on-stack scratch; V must still be sum w_k phi_k.
  const int n = 17;
  std::vector<int> dims(n);
  for (int i = 0; i < n; ++i) dims[i] = i;
  const RbfNetwork net(UnitBox(n), dims, {2, 1.0, 1.2, true});
  const Vector w = Vector::LinSpaced(net.Size(), 0.0, 1.0);
  const Vector x = Vector::Constant(n, 0.3);
  RbfFeatures f;
  Vector gradient;
  const double v = net.Evaluate(w, x, &gradient, &f);
  double sum = 0;
  for (std::size_t k = 0; k < f.index.size(); ++k) sum += w[f.index[k]] * f.value[k];
  EXPECT_NEAR(v, sum, 1e-12);
  EXPECT_EQ(gradient.size(), n);
  EXPECT_TRUE(gradient.allFinite());
}

// A grid of its own per dimension: centres where they were asked for, and the box
// constructor's grid is the same grid.
TEST(RbfGrid, PerDimensionCountsPlaceTheCentresAsAsked) {
  const RbfGridConfig config{8, 1.0, 3.0, true};
  const RbfNetwork net({0, 2}, {0.5, -1.0}, {0.1, 0.25}, {5, 9}, config);
  EXPECT_EQ(net.Size(), 45);
  const Vector base = Vector::Constant(3, 7.0);
  const Vector c = net.CentrePoint(2 * 1 + 3 * 9, base);  // dimension 0 strides 9
  EXPECT_DOUBLE_EQ(c[0], 0.5 + 3 * 0.1);
  EXPECT_DOUBLE_EQ(c[1], 7.0);
  EXPECT_DOUBLE_EQ(c[2], -1.0 + 2 * 0.25);
  const RbfNetwork box(sim::Box{Vector::Zero(1), Vector::Ones(1)}, {0}, config);
  const RbfNetwork same({0}, {0.0}, {1.0 / 7}, {8}, config);
  EXPECT_TRUE(box.SameGrid(same));
  EXPECT_FALSE(box.SameGrid(net));
  EXPECT_THROW(RbfNetwork({0}, {0.0}, {0.0}, {8}, config), std::invalid_argument);
  EXPECT_THROW(RbfNetwork({0}, {0.0}, {0.1}, {RbfNetwork::kMaxCentres + 1}, config), std::invalid_argument);
}

// Far outside a small grid in several dimensions each factor's nearest Gaussian is
// tiny and their product underflowed to 0: V was NaN (it crashed Eq. 9's tie-break).
// Normalised, V there is the corner weight, finite, with a zero gradient.
TEST(RbfGrid, NormalisedValueStaysFiniteFarOutsideTheGrid) {
  const RbfNetwork net({0, 1, 2, 3}, {0, 0, 0, 0}, {0.01, 0.01, 0.01, 0.01}, {8, 8, 8, 8}, {8, 1.0, 3.0, true});
  Vector w = Vector::Zero(net.Size());
  w[net.Size() - 1] = -2.5;  // the corner the far point is nearest to
  Vector g;
  const double v = net.Evaluate(w, Vector::Constant(4, 3.0), &g, nullptr);
  EXPECT_DOUBLE_EQ(v, -2.5);
  EXPECT_TRUE(g.allFinite());
  EXPECT_EQ(g.cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
}  // namespace anticipate::learning
