#include "learning/learner_config.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <sstream>
#include <string>

namespace anticipate::learning {
namespace {

std::string ErrorOf(LearnerConfig& c, const std::string& name, const std::string& value) {
  try {
    SetSetting(c, name, value);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

bool Same(const std::vector<Setting>& a, const std::vector<Setting>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].name != b[i].name || a[i].type != b[i].type || a[i].value != b[i].value) return false;
  return true;
}

TEST(LearnerSettings, EverySettingOnceWithTypeAndDoc) {
  const auto settings = Settings(DefaultConfig());
  std::set<std::string> names;
  for (const Setting& s : settings) {
    EXPECT_TRUE(names.insert(s.name).second) << s.name;
    EXPECT_FALSE(s.doc.empty()) << s.name;
    EXPECT_TRUE(s.type == "bool" || s.type == "int" || s.type == "double" || s.type == "string") << s.name;
  }
  EXPECT_EQ(settings.size(), 39u);
  EXPECT_TRUE(names.count("eta") && names.count("planner") && names.count("early_stopping"));
}

TEST(LearnerSettings, ValuesAsText) {
  const LearnerConfig c = DefaultConfig();
  for (const Setting& s : Settings(c)) {
    if (s.name == "eta") {
      EXPECT_EQ(s.value, "0.02");
    }
    if (s.name == "trials") {
      EXPECT_EQ(s.value, "20");
    }
    if (s.name == "early_stopping") {
      EXPECT_EQ(s.value, "true");
    }
    if (s.name == "rbf_normalised") {
      EXPECT_EQ(s.type, "bool");
    }
    if (s.name == "planner") {
      EXPECT_EQ(s.value, "value_iteration");
    }
    if (s.name == "max_sim_seconds") {
      EXPECT_EQ(s.value, "20000");
    }
  }
}

// Setting every listed value on the other preset gives the preset back, exactly.
TEST(LearnerSettings, SettingsThenSetSettingRoundTrips) {
  for (const auto& [from, to] : {std::pair{PaperConfig(), DefaultConfig()}, std::pair{DefaultConfig(), PaperConfig()}}) {
    LearnerConfig c = from;
    for (const Setting& s : Settings(to)) SetSetting(c, s.name, s.value);
    EXPECT_TRUE(Same(Settings(c), Settings(to))) << to.name;
  }
  // Doubles that need all 17 digits survive too.
  LearnerConfig c = DefaultConfig();
  c.time_step = 1.0 / 120.0;
  c.eta = 0.1 + 0.2;
  LearnerConfig d = DefaultConfig();
  for (const Setting& s : Settings(c)) SetSetting(d, s.name, s.value);
  EXPECT_EQ(d.time_step, 1.0 / 120.0);
  EXPECT_EQ(d.eta, 0.1 + 0.2);
}

TEST(LearnerSettings, SetSettingParsesTheWholeValue) {
  LearnerConfig c = PaperConfig();
  SetSetting(c, "eta", "0.5");
  EXPECT_EQ(c.eta, 0.5);
  SetSetting(c, "rbf_centres", "12");
  EXPECT_EQ(c.rbf_centres, 12);
  SetSetting(c, "model_prior", "1");
  EXPECT_TRUE(c.model_prior);
  SetSetting(c, "model_prior", "false");
  EXPECT_FALSE(c.model_prior);
  SetSetting(c, "planner", "dirl");
  EXPECT_EQ(c.planner, "dirl");
  SetSetting(c, "trials", "50");  // raises max_trials with it, as a scene file does
  EXPECT_EQ(c.trials, 50);
  EXPECT_EQ(c.max_trials, 50);
}

TEST(LearnerSettings, SetSettingErrorsNameTheSettingAndTheValue) {
  LearnerConfig c = DefaultConfig();
  const std::vector<Setting> before = Settings(c);
  const std::string unknown = ErrorOf(c, "etta", "0.1");
  EXPECT_NE(unknown.find("unknown learner setting 'etta'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("0.1"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("eta, nu"), std::string::npos) << unknown;  // lists the known ones
  for (const auto& [name, value] : {std::pair<std::string, std::string>{"eta", "fast"}, {"eta", "0.1x"}, {"eta", ""},
                                    {"trials", "2.5"}, {"trials", "20 "}, {"model_prior", "maybe"}, {"model_prior", "yes"}}) {
    const std::string e = ErrorOf(c, name, value);
    EXPECT_NE(e.find("'" + name + "'"), std::string::npos) << e;
    EXPECT_NE(e.find("cannot read '" + value + "'"), std::string::npos) << e;
  }
  const std::string range = ErrorOf(c, "eta", "-1");
  EXPECT_NE(range.find("learner setting 'eta' = -1 is out of range"), std::string::npos) << range;
  const std::string planner = ErrorOf(c, "planner", "astar");
  EXPECT_NE(planner.find("'planner' = 'astar' is unknown (value_iteration, random, dirl)"), std::string::npos) << planner;
  const std::string max_trials = ErrorOf(c, "max_trials", "5");
  EXPECT_NE(max_trials.find("'max_trials' = 5"), std::string::npos) << max_trials;
  EXPECT_TRUE(Same(Settings(c), before));  // unchanged by every failed set
}

TEST(LearnerSettings, PlannerNamesAreWhatValidateAccepts) {
  const auto& names = PlannerNames();
  ASSERT_EQ(names.size(), 3u);
  for (const auto& n : names) {
    LearnerConfig c = DefaultConfig();
    c.planner = n;
    EXPECT_NO_THROW(c.Validate()) << n;
  }
  LearnerConfig c = DefaultConfig();
  c.planner = "astar";
  EXPECT_THROW(c.Validate(), std::invalid_argument);
}

TEST(LearnerSettings, MarkdownTableHasOneRowPerSetting) {
  const std::string table = SettingsMarkdownTable({PaperConfig(), PaperLiteralConfig(), DefaultConfig()});
  std::istringstream in(table);
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  const auto settings = Settings(PaperConfig());
  ASSERT_EQ(lines.size(), settings.size() + 2);
  EXPECT_EQ(lines[0], "| setting | paper | paper_literal | default | what |");
  EXPECT_EQ(lines[1], "| --- | --- | --- | --- | --- |");
  for (std::size_t i = 0; i < settings.size(); ++i)
    EXPECT_EQ(lines[i + 2].rfind("| `" + settings[i].name + "` | ", 0), 0u) << lines[i + 2];
  EXPECT_NE(table.find("| `trials` | 10 | 10 | 20 | "), std::string::npos) << table;
  EXPECT_NE(table.find("| `early_stopping` | false | false | true | "), std::string::npos) << table;
  EXPECT_NE(table.find("| `rbf_layout` | subtask | invariant | invariant | "), std::string::npos) << table;
}

}  // namespace
}  // namespace anticipate::learning

namespace anticipate::learning {
namespace {

TEST(SettingDependencies, ADependentSwitchFollowsTheSwitchItNeeds) {
  LearnerConfig c = DefaultConfig();  // both dependents on, under their switches
  SetSetting(c, "model_prior", "false");
  SetSetting(c, "sequence_subgoals", "false");
  ApplyDependencies(c, {"model_prior", "sequence_subgoals"});
  EXPECT_FALSE(c.moving_targets);    // nested under model_prior: off with it
  EXPECT_FALSE(c.measured_margins);  // nested under sequence_subgoals
  LearnerConfig on = DefaultConfig();
  ApplyDependencies(on, {});
  EXPECT_TRUE(on.moving_targets);
  EXPECT_TRUE(on.measured_margins);
}

TEST(SettingDependencies, WritingAnInvalidCombinationIsRefusedNamingBoth) {
  LearnerConfig c = PaperConfig();  // sequence_subgoals off
  SetSetting(c, "measured_margins", "true");
  try {
    ApplyDependencies(c, {"measured_margins"});
    FAIL() << "measured_margins without sequence_subgoals was accepted";
  } catch (const SettingError& e) {
    EXPECT_EQ(e.setting(), "measured_margins");
    const std::string what = e.what();
    EXPECT_NE(what.find("'measured_margins' = true needs 'sequence_subgoals' = true"), std::string::npos) << what;
  }
  for (const SettingDependency& d : SettingDependencies()) {  // every pair names two real bools
    bool found_setting = false, found_needs = false;
    for (const Setting& s : Settings(c)) {
      found_setting |= s.name == d.setting && s.type == "bool";
      found_needs |= s.name == d.needs && s.type == "bool";
    }
    EXPECT_TRUE(found_setting && found_needs) << d.setting << " / " << d.needs;
  }
}

}  // namespace
}  // namespace anticipate::learning
