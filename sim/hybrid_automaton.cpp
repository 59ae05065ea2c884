#include "sim/hybrid_automaton.h"

#include <stdexcept>

namespace anticipate::sim {

Polytope HybridAutomaton::Guard(int transition) const {
  const Transition& t = transitions.at(transition);
  Polytope guard = locations.at(t.from).InvariantSet();
  guard.constraints.insert(guard.constraints.end(), t.guard_constraints.begin(),
                           t.guard_constraints.end());
  return guard;
}

Vector HybridAutomaton::InputLimits() const {
  Vector limits(InputDimension());
  for (int i = 0; i < InputDimension(); ++i) limits[i] = inputs[i].max;
  return limits;
}

int HybridAutomaton::FindLocation(const std::string& name) const {
  for (std::size_t i = 0; i < locations.size(); ++i)
    if (locations[i].name == name) return static_cast<int>(i);
  return -1;
}

int HybridAutomaton::FindVariable(const std::string& name) const {
  for (std::size_t i = 0; i < variables.size(); ++i)
    if (variables[i].name == name) return static_cast<int>(i);
  return -1;
}

const char* ToString(WorldAction::Verb verb) {
  switch (verb) {
    case WorldAction::Verb::kAttach: return "attach";
    case WorldAction::Verb::kDetach: return "detach";
  }
  return "?";
}

bool ParseVerb(const std::string& text, WorldAction::Verb& verb) {
  for (WorldAction::Verb v : {WorldAction::Verb::kAttach, WorldAction::Verb::kDetach})
    if (text == ToString(v)) {
      verb = v;
      return true;
    }
  return false;
}

namespace {
bool PaperName(const std::string& name) {
  return name.size() >= 2 && name[0] == 'z' &&
         name.find_first_not_of("0123456789", 1) == std::string::npos;
}
}  // namespace

std::string HybridAutomaton::TransitionLabel(int transition) const {
  const Transition& t = transitions.at(transition);
  const std::string& a = locations.at(t.from).name;
  const std::string& b = locations.at(t.to).name;
  if (PaperName(a) && PaperName(b)) return a.substr(1) + b.substr(1);
  return a + "-" + b;
}

void Validate(const HybridAutomaton& ha) {
  const long n = ha.StateDimension(), m = ha.InputDimension();
  auto fail = [](const std::string& why) { throw std::invalid_argument("hybrid automaton: " + why); };
  if (n == 0) fail("no state variables");
  if (ha.locations.empty()) fail("no locations");
  for (const auto& z : ha.locations) {
    if (z.A.rows() != n || z.A.cols() != n || z.B.rows() != n || z.B.cols() != m || z.c.size() != n)
      fail("flow of location '" + z.name + "' has wrong dimensions");
    if (z.invariant.lo.size() != n || z.invariant.hi.size() != n)
      fail("invariant of location '" + z.name + "' has wrong dimensions");
    if ((z.invariant.lo.array() > z.invariant.hi.array()).any())
      fail("invariant of location '" + z.name + "' is inverted");
  }
  const int nz = static_cast<int>(ha.locations.size());
  for (const auto& t : ha.transitions) {
    if (t.from < 0 || t.from >= nz || t.to < 0 || t.to >= nz) fail("transition between unknown locations");
    if (t.reset.map.rows() != n || t.reset.map.cols() != n || t.reset.offset.size() != n)
      fail("reset has wrong dimensions");
    for (const auto& c : t.guard_constraints)
      if (c.a.size() != n) fail("guard constraint has wrong dimension");
  }
  const Task& task = ha.task;
  if (task.initial_location < 0 || task.initial_location >= nz || task.final_location < 0 ||
      task.final_location >= nz)
    fail("task names an unknown location");
  if (task.initial_state.size() != n || task.final_set.lo.size() != n || task.final_set.hi.size() != n)
    fail("task has wrong dimensions");
}

}  // namespace anticipate::sim
