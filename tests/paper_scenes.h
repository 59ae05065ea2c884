#pragma once
// The paper's scenes as the tests load them, in one place.
#include <string>

#include "learning/subgoal_automaton.h"
#include "scenes/scene_loader.h"

namespace anticipate::testing {

inline std::string ScenePath(const std::string& file) { return std::string(ANTICIPATE_SOURCE_DIR) + "/scenes/" + file; }

inline scenes::Scene PaperArm2dof() { return *scenes::LoadScene(ScenePath("paper_arm2dof.yaml")); }

inline learning::SubgoalAutomaton PaperArm2dofSga() { return learning::BuildSubgoalAutomaton(PaperArm2dof().automaton); }

}  // namespace anticipate::testing
