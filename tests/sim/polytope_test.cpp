#include "sim/polytope.h"

#include <gtest/gtest.h>

namespace anticipate::sim {
namespace {

Polytope Slab() {
  // [0,1]^2 with |x - y| <= 0.01: a thin diagonal band.
  Polytope p{{Vector::Zero(2), Vector::Ones(2)}, {}};
  p.constraints.push_back({(Vector(2) << 1, -1).finished(), -0.01, 0.01});
  return p;
}

TEST(Polytope, MembershipAndViolation) {
  const Polytope p = Slab();
  EXPECT_TRUE(p.Contains((Vector(2) << 0.5, 0.505).finished()));
  EXPECT_FALSE(p.Contains((Vector(2) << 0.5, 0.6).finished()));
  // Distance to the band along its normal: (0.1 - 0.01) / sqrt(2).
  EXPECT_NEAR(p.Violation((Vector(2) << 0.5, 0.6).finished()), 0.09 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(p.Violation((Vector(2) << 1.5, 1.5).finished()), 0.5, 1e-12);
  EXPECT_EQ(p.Violation((Vector(2) << 0.3, 0.3).finished()), 0.0);
}

TEST(Polytope, SamplesAreInsideSeededAndSpread) {
  const Polytope p = Slab();
  Rng a(7), b(7), c(8);
  const auto s1 = SampleUniform(p, 2000, a);
  const auto s2 = SampleUniform(p, 2000, b);
  const auto s3 = SampleUniform(p, 2000, c);
  ASSERT_EQ(s1.size(), 2000u);
  double mean = 0;
  for (std::size_t i = 0; i < s1.size(); ++i) {
    EXPECT_TRUE(p.Contains(s1[i], 1e-12));
    EXPECT_EQ(s1[i], s2[i]);  // same seed, same samples
    mean += s1[i][0] / s1.size();
  }
  EXPECT_NE(s1[0], s3[0]);
  EXPECT_NEAR(mean, 0.5, 0.03);  // uniform along the band
}

TEST(Polytope, SamplesInAnAffineSubspace) {
  Polytope box{{Vector::Zero(3), Vector::Ones(3)}, {}};
  const Vector origin = (Vector(3) << 0.2, 0.3, 0.4).finished();
  const Matrix basis = (Matrix(3, 1) << 1, 0, 0).finished();  // only x moves
  Rng rng(1);
  const auto s = SampleUniform(box, origin, basis, 500, rng);
  ASSERT_EQ(s.size(), 500u);
  double lo = 1, hi = 0;
  for (const auto& x : s) {
    EXPECT_EQ(x[1], 0.3);
    EXPECT_EQ(x[2], 0.4);
    lo = std::min(lo, x[0]);
    hi = std::max(hi, x[0]);
  }
  EXPECT_LT(lo, 0.02);
  EXPECT_GT(hi, 0.98);
}

TEST(Polytope, EmptySetGivesNoSamples) {
  Polytope p{{Vector::Zero(2), Vector::Ones(2)}, {}};
  p.constraints.push_back({(Vector(2) << 1, 1).finished(), 3.0, 4.0});
  Rng rng(1);
  EXPECT_TRUE(SampleUniform(p, 10, rng).empty());
}

TEST(Polytope, VeryThinGuardsAreStillSampled) {
  // The 2-DOF scene's g32 inside the with-ball invariant: three thin constraints in 4-D.
  Polytope p{{(Vector(4) << 0.5, -3.14, 0.5, -3.14).finished(), (Vector(4) << 1.2, 3.14, 1.2, 3.14).finished()}, {}};
  p.constraints.push_back({(Vector(4) << 1, 0, -1, 0).finished(), -0.01, 0.01});
  p.constraints.push_back({(Vector(4) << 0, 1, 0, -1).finished(), -0.01, 0.01});
  p.constraints.push_back({(Vector(4) << 0, 1, 0, 0).finished(), -0.01, 0.01});
  Rng rng(3);
  const auto s = SampleUniform(p, 300, rng);
  ASSERT_EQ(s.size(), 300u);
  for (const auto& x : s) EXPECT_TRUE(p.Contains(x, 1e-12));
}

}  // namespace
}  // namespace anticipate::sim
