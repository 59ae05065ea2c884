#include "sim/expression.h"

#include <gtest/gtest.h>

#include <numbers>

namespace anticipate::sim {
namespace {

TEST(Expression, EvaluatesArithmeticPiAndParameters) {
  EXPECT_DOUBLE_EQ(EvaluateExpression("pi/3"), std::numbers::pi / 3);
  EXPECT_DOUBLE_EQ(EvaluateExpression("-0.5*pi"), -0.5 * std::numbers::pi);
  EXPECT_DOUBLE_EQ(EvaluateExpression("1/(m_a + m_b)", {{"m_a", 1.0}, {"m_b", 0.5}}), 1.0 / 1.5);
  EXPECT_DOUBLE_EQ(EvaluateExpression(" 2 - 3 - 4 "), -5.0);
  EXPECT_DOUBLE_EQ(EvaluateExpression("1e-2"), 0.01);
}

TEST(Expression, RejectsGarbageWithTheText) {
  EXPECT_THROW(EvaluateExpression("pi/"), ExpressionError);
  EXPECT_THROW(EvaluateExpression("2 3"), ExpressionError);
  EXPECT_THROW(EvaluateExpression("(1"), ExpressionError);
  EXPECT_THROW(EvaluateExpression("1/0"), ExpressionError);
  try {
    EvaluateExpression("m_c + 1");
    FAIL();
  } catch (const ExpressionError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown name 'm_c'"), std::string::npos);
  }
}

}  // namespace
}  // namespace anticipate::sim
