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

TEST(Expression, BoundsNestingAndLengthInsteadOfRunningOutOfStack) {
  EXPECT_DOUBLE_EQ(EvaluateExpression(std::string(50, '(') + "2" + std::string(50, ')')), 2.0);
  const std::string deep = std::string(30000, '(') + "1" + std::string(30000, ')');
  try {
    EvaluateExpression(deep);
    FAIL() << "30000 levels must be refused";
  } catch (const ExpressionError& e) {
    EXPECT_NE(std::string(e.what()).find("longer than the 4096 allowed"), std::string::npos) << e.what();
  }
  const std::string nested = std::string(1000, '(') + "1" + std::string(1000, ')');
  try {
    EvaluateExpression(nested);
    FAIL() << "1000 levels must be refused";
  } catch (const ExpressionError& e) {
    EXPECT_NE(std::string(e.what()).find("nested deeper than 100 levels"), std::string::npos) << e.what();
  }
  EXPECT_THROW(EvaluateExpression(std::string(2000, '-') + "1"), ExpressionError);
}

TEST(Expression, NumbersAreDecimalSubnormalsReadAndOverflowIsAnError) {
  EXPECT_NEAR(EvaluateExpression("1e-310") * 1e300, 1e-10, 1e-20);  // subnormal: fewer digits
  EXPECT_DOUBLE_EQ(EvaluateExpression("2.5e3"), 2500.0);
  EXPECT_THROW(EvaluateExpression("0x10"), ExpressionError);
  EXPECT_THROW(EvaluateExpression("1e309"), ExpressionError);
}

}  // namespace
}  // namespace anticipate::sim
