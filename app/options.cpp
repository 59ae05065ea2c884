// Option helpers shared by the commands.
#include <sstream>

#include "app/commands.h"
#include "experiment/sweep.h"
#include "learning/learner_config.h"

namespace po = boost::program_options;

namespace anticipate::app {

std::vector<std::pair<std::string, std::string>> ParseSettingList(const po::variables_map& vm, const std::string& option) {
  std::vector<std::pair<std::string, std::string>> out;
  if (!vm.count(option)) return out;
  for (const auto& item : vm[option].as<std::vector<std::string>>()) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw po::error("--" + option + " '" + item + "': expected NAME=VALUE");
    // A second value for one setting would silently win over the first (a repeated
    // --seed is refused too): refuse it, naming both; a path and its flat name are one
    // setting (the old pair sequence_subgoals / reachable_candidates may both be given).
    const std::string mine = item.substr(0, eq), my_path = learning::SettingPath(mine);
    auto pair = [](const std::string& n) { return n == "sequence_subgoals" || n == "reachable_candidates"; };
    for (const auto& [name, value] : out)
      if (name == mine || (!my_path.empty() && learning::SettingPath(name) == my_path && !(pair(name) && pair(mine))))
        throw po::error("--" + option + " '" + item + "': " + name + " is already given (--" + option + " '" + name + "=" +
                        value + "'); give each setting once");
    out.emplace_back(item.substr(0, eq), item.substr(eq + 1));
  }
  return out;
}

std::vector<std::string> SplitList(const std::string& list) { return experiment::SplitList(list); }

}  // namespace anticipate::app
