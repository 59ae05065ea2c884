#pragma once
// The paper's Fig. 6 for a run: value-function slices of each subtask of the final
// sequence over two state dimensions with the trajectory on top (a-e), and the state
// over time with the location switches marked (f); and the learning curve of every
// subtask that ran learning trials, per iteration (learning_<iteration>_<from>_<to>:
// greedy-rollout distance and success, mean |TD error|, against trials and TD
// samples). Data files and gnuplot scripts (plots.gp, learning.gp) are written to
// DIR/plots/; gnuplot (gnuplot-nox) draws the PNGs where installed.
#include <string>

#include "learning/run.h"
#include "scenes/scene_loader.h"

namespace anticipate::app {

// Writes into `plots_dir`; returns a one-line report naming `shown_dir` (where the
// folder will be once the run is in place): what was written, or why the PNGs were
// not drawn. gnuplot runs through render::RunProgram; a stop signal ends it and
// throws Interrupted (app/stop.h).
std::string WritePlots(const scenes::Scene& scene, const learning::SubgoalAutomaton& sga,
                       const learning::Run& learner, const learning::SolveResult& result,
                       const std::string& plots_dir, const std::string& shown_dir);

}  // namespace anticipate::app
