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
  EXPECT_EQ(settings.size(), 60u);
  EXPECT_TRUE(names.count("td.eta") && names.count("upper.planner") && names.count("trainer.early_stopping"));
  // Every leaf sits in one of the components' groups, and every flat name is one leaf's.
  std::set<std::string> aliases;
  for (const Setting& s : settings) {
    const std::string group = s.name.substr(0, s.name.find('.'));
    EXPECT_TRUE(group == "budget" || group == "upper" || group == "subgoals" || group == "value" || group == "trainer" ||
                group == "td")
        << s.name;
    if (!s.alias.empty()) EXPECT_TRUE(aliases.insert(s.alias).second) << s.alias;
  }
}

TEST(LearnerSettings, EveryFlatNameSetsWhatItsPathSets) {
  for (const Setting& s : Settings(DefaultConfig())) {
    if (s.alias.empty()) continue;
    EXPECT_EQ(SettingPath(s.alias), s.name);
    EXPECT_EQ(SettingPath(s.name), s.name);
    // The other preset's value, through either name: the same config.
    const Setting* other = nullptr;
    const auto paper = Settings(PaperConfig());
    for (const Setting& p : paper)
      if (p.name == s.name) other = &p;
    ASSERT_NE(other, nullptr);
    LearnerConfig by_alias = DefaultConfig(), by_path = DefaultConfig();
    if (s.name == "trainer.max_trials" && std::stoi(other->value) < by_alias.trainer.trials) continue;  // < trials
    SetSetting(by_alias, s.alias, other->value);
    SetSetting(by_path, s.name, other->value);
    EXPECT_TRUE(Same(Settings(by_alias), Settings(by_path))) << s.alias;
  }
  EXPECT_EQ(SettingPath("model_routes"), "upper.routes");
  EXPECT_EQ(SettingPath("parallel_batches"), "trainer.batches");
  EXPECT_EQ(SettingPath("sequence_subgoals"), "subgoals.policy");
  EXPECT_EQ(SettingPath("reachable_candidates"), "subgoals.policy");
  EXPECT_EQ(SettingPath("no_such_thing"), "");
}

// The old pairs of booleans still mean what they meant, in either order of writing.
TEST(LearnerSettings, OldBooleansSpellTheNamedChoices) {
  struct Case {
    const char* preset;
    const char* sequence;   // sequence_subgoals, or nullptr: not written
    const char* reachable;  // reachable_candidates, or nullptr
    const char* policy;
  };
  const Case cases[] = {
      {"default", "false", "false", "whole_guard"}, {"default", "false", nullptr, "reachable"},
      {"default", nullptr, "false", "sequence"},     {"paper_literal", "false", "true", "reachable"},
      {"paper_literal", "true", "false", "sequence"}, {"paper", nullptr, "false", "whole_guard"},
      {"paper", "true", nullptr, "sequence"},
  };
  for (const Case& k : cases)
    for (bool reachable_first : {false, true}) {
      std::vector<std::pair<std::string, std::string>> set;
      if (k.sequence) set.emplace_back("sequence_subgoals", k.sequence);
      if (k.reachable) set.emplace(reachable_first ? set.begin() : set.end(), "reachable_candidates", k.reachable);
      LearnerConfig c = PresetConfig(k.preset);
      SetSettings(c, set);
      EXPECT_EQ(c.subgoals.policy, k.policy) << k.preset << " " << (k.sequence ? k.sequence : "-") << " "
                                             << (k.reachable ? k.reachable : "-") << (reachable_first ? " (reachable first)" : "");
    }
  LearnerConfig c = PaperConfig();
  SetSetting(c, "model_routes", "true");
  EXPECT_EQ(c.upper.routes, "model_feasible");
  SetSetting(c, "parallel_batches", "1");
  EXPECT_EQ(c.trainer.batches, "parallel");
  SetSetting(c, "parallel_batches", "false");
  EXPECT_EQ(c.trainer.batches, "sequential");
  EXPECT_NE(ErrorOf(c, "model_routes", "model_feasible").find("cannot read 'model_feasible' as bool"), std::string::npos);
  EXPECT_NE(ErrorOf(c, "upper.routes", "sometimes").find("'upper.routes' = 'sometimes' is unknown (all, model_feasible)"),
            std::string::npos);
}

TEST(LearnerSettings, ValuesAsText) {
  const LearnerConfig c = DefaultConfig();
  for (const Setting& s : Settings(c)) {
    if (s.name == "td.eta") {
      EXPECT_EQ(s.value, "0.02");
    }
    if (s.name == "trainer.trials") {
      EXPECT_EQ(s.value, "20");
    }
    if (s.name == "trainer.early_stopping") {
      EXPECT_EQ(s.value, "true");
    }
    if (s.name == "value.rbf.normalised") {
      EXPECT_EQ(s.type, "bool");
    }
    if (s.name == "upper.planner") {
      EXPECT_EQ(s.value, "value_iteration");
    }
    if (s.name == "budget.max_sim_seconds") {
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
  c.td.time_step = 1.0 / 120.0;
  c.td.eta = 0.1 + 0.2;
  LearnerConfig d = DefaultConfig();
  for (const Setting& s : Settings(c)) SetSetting(d, s.name, s.value);
  EXPECT_EQ(d.td.time_step, 1.0 / 120.0);
  EXPECT_EQ(d.td.eta, 0.1 + 0.2);
}

TEST(LearnerSettings, SetSettingParsesTheWholeValue) {
  LearnerConfig c = PaperConfig();
  SetSetting(c, "eta", "0.5");
  EXPECT_EQ(c.td.eta, 0.5);
  SetSetting(c, "rbf_centres", "12");
  EXPECT_EQ(c.value.rbf.centres, 12);
  SetSetting(c, "model_prior", "1");
  EXPECT_TRUE(c.value.model_prior.enabled);
  SetSetting(c, "model_prior", "false");
  EXPECT_FALSE(c.value.model_prior.enabled);
  SetSetting(c, "planner", "dirl");
  EXPECT_EQ(c.upper.planner, "dirl");
  SetSetting(c, "trials", "50");  // raises max_trials with it, as a scene file does
  EXPECT_EQ(c.trainer.trials, 50);
  EXPECT_EQ(c.trainer.max_trials, 50);
}

TEST(LearnerSettings, SetSettingErrorsNameTheSettingAndTheValue) {
  LearnerConfig c = DefaultConfig();
  const std::vector<Setting> before = Settings(c);
  const std::string unknown = ErrorOf(c, "etta", "0.1");
  EXPECT_NE(unknown.find("unknown learner setting 'etta'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("0.1"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("td.eta, td.nu"), std::string::npos) << unknown;  // lists the known ones
  EXPECT_NE(unknown.find("did you mean 'eta'"), std::string::npos) << unknown;
  for (const auto& [name, value] : {std::pair<std::string, std::string>{"eta", "fast"}, {"eta", "0.1x"}, {"eta", ""},
                                    {"trials", "2.5"}, {"trials", "20 "}, {"model_prior", "maybe"}, {"model_prior", "yes"}}) {
    const std::string e = ErrorOf(c, name, value);
    EXPECT_NE(e.find("'" + name + "'"), std::string::npos) << e;
    EXPECT_NE(e.find("cannot read '" + value + "'"), std::string::npos) << e;
  }
  const std::string range = ErrorOf(c, "eta", "-1");
  EXPECT_NE(range.find("learner setting 'td.eta' = -1 is out of range"), std::string::npos) << range;
  const std::string planner = ErrorOf(c, "planner", "astar");
  EXPECT_NE(planner.find("'upper.planner' = 'astar' is unknown (value_iteration, random, dirl)"), std::string::npos) << planner;
  const std::string max_trials = ErrorOf(c, "trainer.max_trials", "5");
  EXPECT_NE(max_trials.find("'trainer.max_trials' = 5"), std::string::npos) << max_trials;
  EXPECT_TRUE(Same(Settings(c), before));  // unchanged by every failed set
}

TEST(LearnerSettings, PlannerNamesAreWhatValidateAccepts) {
  const auto& names = PlannerNames();
  ASSERT_EQ(names.size(), 3u);
  for (const auto& n : names) {
    LearnerConfig c = DefaultConfig();
    c.upper.planner = n;
    EXPECT_NO_THROW(c.Validate()) << n;
  }
  LearnerConfig c = DefaultConfig();
  c.upper.planner = "astar";
  EXPECT_THROW(c.Validate(), std::invalid_argument);
}

// `learning` is `default` without the model (no prior, no refit) and with its own
// TD choices; every other setting that acts is the default's.
TEST(LearnerSettings, LearningPresetIsTheDefaultWithoutTheModel) {
  const LearnerConfig learning = PresetConfig("learning");
  EXPECT_EQ(learning.name, "learning");
  EXPECT_FALSE(learning.value.model_prior.enabled);
  EXPECT_FALSE(learning.trainer.model_refit);
  EXPECT_TRUE(learning.trainer.td_learning);
  EXPECT_NO_THROW(learning.Validate());
  const std::set<std::string> own = {"value.rbf.budget", "trainer.stall_seconds", "trainer.max_trials",
                                     "trainer.model_refit", "value.model_prior.enabled", "td.nu",
                                     "value.approximator", "trainer.trials", "td.input_hold"};
  const auto a = Settings(learning), d = Settings(DefaultConfig());
  ASSERT_EQ(a.size(), d.size());
  std::set<std::string> differ;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].value != d[i].value && a[i].name.rfind("value.model_prior.", 0) != 0) differ.insert(a[i].name);
  differ.insert("value.model_prior.enabled");
  EXPECT_EQ(differ, own);
  // What the model prior's own leaves say does not act: they are left at their unset values.
  EXPECT_FALSE(learning.value.model_prior.deviation_td);
  EXPECT_FALSE(learning.value.model_prior.moving_targets);
  EXPECT_EQ(std::count(PresetNames().begin(), PresetNames().end(), "learning"), 1);
}

TEST(LearnerSettings, MarkdownTableHasOneRowPerSetting) {
  const std::string table = SettingsMarkdownTable({PaperConfig(), PaperLiteralConfig(), DefaultConfig()});
  std::istringstream in(table);
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  const auto settings = Settings(PaperConfig());
  ASSERT_EQ(lines.size(), settings.size() + 2);
  EXPECT_EQ(lines[0], "| setting | flat name | paper | paper_literal | default | what |");
  EXPECT_EQ(lines[1], "| --- | --- | --- | --- | --- | --- |");
  for (std::size_t i = 0; i < settings.size(); ++i)
    EXPECT_EQ(lines[i + 2].rfind("| `" + settings[i].name + "` | ", 0), 0u) << lines[i + 2];
  EXPECT_NE(table.find("| `trainer.trials` | `trials` | 10 | 10 | 20 | "), std::string::npos) << table;
  EXPECT_NE(table.find("| `trainer.early_stopping` | `early_stopping` | false | false | true | "), std::string::npos) << table;
  EXPECT_NE(table.find("| `value.rbf.layout` | `rbf_layout` | subtask | invariant | invariant | "), std::string::npos) << table;
  EXPECT_NE(table.find("| `subgoals.policy` | `sequence_subgoals`, `reachable_candidates` | reachable | whole_guard | sequence | "),
            std::string::npos) << table;
  EXPECT_NE(table.find("(only where subgoals.policy = sequence) |"), std::string::npos) << table;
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
  EXPECT_FALSE(c.value.model_prior.moving_targets);    // nested under model_prior: off with it
  EXPECT_FALSE(c.subgoals.sequence.measured_margins);  // nested under sequence_subgoals
  LearnerConfig on = DefaultConfig();
  ApplyDependencies(on, {});
  EXPECT_TRUE(on.value.model_prior.moving_targets);
  EXPECT_TRUE(on.subgoals.sequence.measured_margins);
}

TEST(SettingDependencies, WritingAnInvalidCombinationIsRefusedNamingBoth) {
  LearnerConfig c = PaperConfig();  // the reachable policy
  SetSetting(c, "measured_margins", "true");
  for (const std::string& written : {"measured_margins", "subgoals.sequence.measured_margins"}) {
    try {
      ApplyDependencies(c, {written});
      FAIL() << "measured_margins without the sequence policy was accepted";
    } catch (const SettingError& e) {
      EXPECT_EQ(e.setting(), "subgoals.sequence.measured_margins");
      const std::string what = e.what();
      EXPECT_NE(what.find("'" + written + "'"), std::string::npos) << what;
      EXPECT_NE(what.find("acts only where 'subgoals.policy' = sequence"), std::string::npos) << what;
    }
  }
  // A number nested under a switch acts nowhere where the switch is off: let be, so
  // that an ablation without the prior keeps a scene's own weight for the runs with it.
  LearnerConfig d = DefaultConfig();
  SetSetting(d, "model_prior", "false");
  EXPECT_NO_THROW(ApplyDependencies(d, {"unremovable_weight", "model_prior"}));
  EXPECT_EQ(d.value.model_prior.unremovable_weight, 100.0);
  EXPECT_FALSE(d.value.model_prior.moving_targets);  // the switch inside is off with it
  // Turned off explicitly under an unmet condition: nothing to refuse.
  LearnerConfig off = PaperConfig();
  EXPECT_NO_THROW(ApplyDependencies(off, {"measured_margins", "moving_targets"}));
  // skip_unreachable acts only under the Eq. 9 policies.
  LearnerConfig e = DefaultConfig();
  SetSetting(e, "skip_unreachable", "true");
  EXPECT_THROW(ApplyDependencies(e, {"skip_unreachable"}), SettingError);
  // Every dependency is a leaf of a group, conditional on a leaf that exists.
  const auto all = Settings(c);
  for (const SettingDependency& dep : SettingDependencies()) {
    bool found_setting = false, found_needs = false;
    for (const Setting& s : all) {
      found_setting |= s.name == dep.setting && !s.when.empty();
      found_needs |= s.name == dep.needs;
    }
    EXPECT_TRUE(found_setting && found_needs) << dep.setting << " / " << dep.needs;
    EXPECT_EQ(dep.setting.rfind(dep.needs.substr(0, dep.needs.rfind('.') + 1), 0), 0u)
        << dep.setting << " does not live inside " << dep.needs << "'s group";
  }
  EXPECT_EQ(SettingDependencies().size(), 13u);  // eq9: 1, sequence: 2, model_prior: 3, random_features: 2, auto: 1, trace: 2, actor: 2
}

}  // namespace
}  // namespace anticipate::learning
