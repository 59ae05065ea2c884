// `anticipate check` and `anticipate plan`.
#include <boost/program_options.hpp>

#include <iomanip>
#include <iostream>

#include "app/commands.h"
#include "app/report.h"
#include "learning/subgoal_automaton.h"
#include "learning/value_iteration.h"
#include "scenes/chain.h"
#include "scenes/feasibility.h"
#include "scenes/scene_loader.h"
#include "scenes/scene_ref.h"

namespace po = boost::program_options;

namespace anticipate::app {

bool ParseScene(const std::string& name, const std::string& summary, const std::vector<std::string>& args,
                       po::options_description& options, po::variables_map& vm) {
  options.add_options()("help,h", "show this help")("scene", po::value<std::string>(),
                                                         "a scene file (YAML), a shipped scene (paper_arm2dof), a family "
                                                         "instance NAME:SPLIT:K or chainN");
  po::positional_options_description positional;
  positional.add("scene", 1);
  po::store(po::command_line_parser(args).options(options).positional(positional).run(), vm);
  po::notify(vm);
  if (vm.count("help")) {
    std::cout << "usage: anticipate " << name << " SCENE [options]\n" << summary << "\n\n" << options;
    return false;
  }
  if (!vm.count("scene")) throw po::error("missing the SCENE argument (see --help)");
  return true;
}

int RunCheck(const std::vector<std::string>& args) {
  po::options_description options("options");
  po::variables_map vm;
  if (!ParseScene("check", "Validates a scene and prints its hybrid automaton, its subgoal automaton and whether its task is feasible in the model.",
                         args, options, vm))
    return 0;
  const auto loaded = scenes::LoadSceneRef(vm["scene"].as<std::string>());
  const scenes::Scene& scene = *loaded;
  PrintAutomaton(std::cout, scene.automaton);
  PrintSubgoalAutomaton(std::cout, learning::BuildSubgoalAutomaton(scene.automaton));
  // Valid is not solvable: the same line `family generate` writes, from the model
  // alone (the default configuration's trial_seconds), so that a task `solve` ends
  // as infeasible at once is not reported as merely ok.
  std::cout << "model: " << scenes::CheckFeasibility(scene, scene.Config("default")).summary << "\n";
  std::cout << "ok: " << scene.path << "\n";
  return 0;
}

int RunPlan(const std::vector<std::string>& args) {
  po::options_description options("options");
  options.add_options()("config", po::value<std::string>()->default_value("default"),
                        "learner configuration whose initial reward is used: paper | default");
  po::variables_map vm;
  if (!ParseScene("plan", "Runs the first value iteration (Alg. 1) with every SGA reward at its initial value.",
                         args, options, vm))
    return 0;
  const auto loaded = scenes::LoadSceneRef(vm["scene"].as<std::string>());
  const scenes::Scene& scene = *loaded;
  const auto& config = scene.Config(vm["config"].as<std::string>());
  const auto sga = learning::BuildSubgoalAutomaton(scene.automaton);
  const std::vector<double> rewards(sga.edges.size(), config.upper.initial_reward);
  const auto result = learning::RunValueIteration(sga, rewards);
  std::cout << "value iteration: " << result.sweeps << " sweeps, " << (result.converged ? "converged" : "NOT converged")
            << ", every reward " << config.upper.initial_reward << "\n";
  PrintValueTable(std::cout, sga, {result.values}, {result.sequence}, {"W^0"});
  std::cout << "sequence: " << SequenceText(sga, result.sequence) << "\n";
  if (result.sequence.empty()) {
    // Exit 1 alone said nothing of why.
    const auto& ha = scene.automaton;
    std::cerr << "anticipate plan: no sequence of the subgoal automaton reaches sF: no chain of transitions leads from "
                 "the initial location '"
              << ha.locations[ha.task.initial_location].name << "' to the final location '"
              << ha.locations[ha.task.final_location].name << "' (" << sga.edges.size()
              << " subgoal-automaton edges)\n";
    return 1;
  }
  return 0;
}

int RunChain(const std::vector<std::string>& args) {
  po::options_description options("options");
  options.add_options()("help,h", "show this help")("locations", po::value<int>(), "number of locations (2..1000)");
  po::positional_options_description positional;
  positional.add("locations", 1);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(options).positional(positional).run(), vm);
  po::notify(vm);
  if (vm.count("help")) {
    std::cout << "usage: anticipate chain N > chainN.yaml\nPrints a generated scene: a chain of N locations (for scaling "
                 "benchmarks).\n\n"
              << options;
    return 0;
  }
  if (!vm.count("locations")) throw po::error("missing the N argument (see --help)");
  const int n = vm["locations"].as<int>();
  if (n < 2 || n > 1000) throw po::error("N must be in 2..1000, got " + std::to_string(n));
  std::cout << scenes::WriteSceneYaml(scenes::ChainSceneSpec(n));
  return 0;
}

}  // namespace anticipate::app
