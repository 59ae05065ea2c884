// "Did you mean" (sim/names.h): the near names, nearest first, and none for a far one.
#include "sim/names.h"

#include <gtest/gtest.h>

namespace {

using anticipate::sim::DidYouMean;
using anticipate::sim::NearestNames;

TEST(Names, TyposFindTheNameAndFarWordsNothing) {
  const std::vector<std::string> known = {"relocate2dof", "carriage1dof", "two_balls2dof", "physics2dof"};
  EXPECT_EQ(NearestNames("relocate2dfo", known), std::vector<std::string>{"relocate2dof"});  // transposition
  EXPECT_EQ(NearestNames("Relocate2dof", known), std::vector<std::string>{"relocate2dof"});  // case ignored
  EXPECT_EQ(NearestNames("carriage", known), std::vector<std::string>{});
  EXPECT_EQ(NearestNames("banana", known), std::vector<std::string>{});
  EXPECT_EQ(DidYouMean("two_ball2dof", known), "; did you mean 'two_balls2dof'?");
  EXPECT_EQ(DidYouMean("slove", {"solve", "check", "plan"}), "; did you mean 'solve'?");
  EXPECT_EQ(DidYouMean("bech", {"bench", "check"}), "; did you mean 'bench'?");
  EXPECT_EQ(DidYouMean("ab", {"ac", "ad", "ae", "af"}), "; did you mean 'ac', 'ad' or 'ae'?");
  EXPECT_EQ(DidYouMean("", {"a"}), "");
}

}  // namespace
