// libFuzzer target: scene text -> check (as fuzz_scene) and, for a scene that passes,
// a bounded solve on the analytic plant (issue 26: numbers that passed `check` and
// then aborted, overflowed or wrote NaN in `solve`). The budget is cut to a few
// iterations, trials and simulated seconds, and to small automata, so that one input
// stays well under the 5 s timeout. A SceneError or std::invalid_argument from the checks is the documented
// outcome; an abort, a crash, a non-finite number in the result or a sanitizer report
// is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "learning/run.h"
#include "scenes/scene_error.h"
#include "scenes/scene_loader.h"
#include "sim/analytic_plant.h"

namespace {

void Finding(const char* what) {
  std::fprintf(stderr, "fuzz_solve: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace anticipate;
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::shared_ptr<const scenes::Scene> scene;
  try {
    scene = scenes::LoadSceneFromString(text, "fuzz.yaml");
  } catch (const scenes::SceneError&) {
    return 0;  // fuzz_scene checks the messages
  }
  // Large automata are fuzz_scene's: the route check alone (an LP per simple route, up
  // to 2000) takes seconds there, and what is fuzzed here is the numbers.
  if (scene->automaton.locations.size() > 6 || scene->sga.edges.size() > 40) return 0;
  learning::LearnerConfig config = scene->Config("default");
  // A bounded budget: what is fuzzed is the numbers, not the patience.
  config.budget.max_iterations = 1;
  config.trainer.trials = 1;
  config.trainer.max_trials = 1;
  config.value.rbf.centres = std::min(config.value.rbf.centres, 4);
  config.subgoals.samples = std::min(config.subgoals.samples, 50);
  config.subgoals.refine_steps = std::min(config.subgoals.refine_steps, 4);
  config.subgoals.sequence.candidates = std::min(config.subgoals.sequence.candidates, 2);
  config.trainer.trial_seconds = std::min(config.trainer.trial_seconds, 100 * config.td.time_step);
  config.budget.max_sim_seconds = std::min(config.budget.max_sim_seconds, 4 * config.trainer.trial_seconds);
  if (config.td.tau <= config.td.time_step) config.td.tau = 2 * config.td.time_step;
  try {
    config.Validate();
  } catch (const std::invalid_argument&) {
    return 0;  // the cut made the scene's own settings inconsistent: nothing to run
  }
  auto automaton = std::shared_ptr<const sim::HybridAutomaton>(scene, &scene->automaton);
  auto sga = std::shared_ptr<const learning::SubgoalAutomaton>(scene, &scene->sga);
  learning::Run run(automaton, sga, config, 1, std::make_unique<sim::AnalyticPlant>(scene->automaton));
  const learning::SolveResult result = run.Solve();
  if (!result.final_state.allFinite() || !std::isfinite(result.final_error)) Finding("non-finite final state");
  for (const auto& point : result.trajectory)
    if (!point.x.allFinite() || !point.u.allFinite()) Finding("non-finite trajectory point");
  return 0;
}
