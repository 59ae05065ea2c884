// `anticipate settings`: the learner settings as docs/deviations.md's table, generated
// from LearnerConfig::Serialize (a test keeps that table equal to this output).
#include <iostream>

#include "app/commands.h"
#include "learning/learner_config.h"

namespace anticipate::app {

int RunSettings(const std::vector<std::string>& args) {
  for (const auto& a : args) {
    if (a == "--help" || a == "-h") {
      std::cout << "usage: anticipate settings\nPrints every learner setting with its value in each preset (paper, paper_literal, default, learning) "
                   "(a markdown table, as in docs/deviations.md).\n";
      return 0;
    }
    throw boost::program_options::error("unexpected argument '" + a + "' (see --help)");
  }
  std::vector<learning::LearnerConfig> presets;
  for (const std::string& name : learning::PresetNames()) presets.push_back(learning::PresetConfig(name));
  std::cout << learning::SettingsMarkdownTable(presets);
  return 0;
}

}  // namespace anticipate::app
