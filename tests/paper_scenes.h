#pragma once
// The paper's scenes as the tests load them, in one place.
#include <initializer_list>
#include <string>

#include "learning/subgoal_automaton.h"
#include "scenes/scene_loader.h"

namespace anticipate::testing {

inline std::string ScenePath(const std::string& file) { return std::string(ANTICIPATE_SOURCE_DIR) + "/scenes/" + file; }

inline scenes::Scene PaperArm2dof() { return *scenes::LoadScene(ScenePath("paper_arm2dof.yaml")); }

// Loaded once per test binary and shared (the Scene is immutable).
inline const scenes::Scene& CachedArm2dof() {
  static const scenes::Scene scene = PaperArm2dof();
  return scene;
}
inline const scenes::Scene& CachedArm1dof() {
  static const scenes::Scene scene = *scenes::LoadScene(ScenePath("paper_arm1dof.yaml"));
  return scene;
}

// A state vector from a list: V({1.1, 0, 1.1, 0}).
inline sim::Vector V(std::initializer_list<double> values) {
  sim::Vector v(static_cast<int>(values.size()));
  int i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

inline learning::SubgoalAutomaton PaperArm2dofSga() { return learning::BuildSubgoalAutomaton(PaperArm2dof().automaton); }

}  // namespace anticipate::testing
