#include "app/report.h"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace anticipate::app {

std::string VectorText(const sim::Vector& x, int precision) {
  std::ostringstream out;
  out << std::setprecision(precision) << "(";
  for (int i = 0; i < x.size(); ++i) out << (i ? ", " : "") << x[i];
  out << ")";
  return out.str();
}

namespace {
std::string ConstraintText(const sim::HybridAutomaton& ha, const sim::LinearConstraint& c) {
  std::ostringstream out;
  out << std::setprecision(6) << c.lo << " <= ";
  bool first = true;
  for (int d = 0; d < c.a.size(); ++d) {
    if (c.a[d] == 0) continue;
    out << (first ? "" : (c.a[d] < 0 ? " - " : " + "));
    if (first && c.a[d] < 0) out << "-";
    if (std::abs(c.a[d]) != 1) out << std::abs(c.a[d]) << "*";
    out << ha.variables[d].name;
    first = false;
  }
  out << " <= " << c.hi;
  return out.str();
}
}  // namespace

void PrintAutomaton(std::ostream& out, const sim::HybridAutomaton& ha) {
  out << "hybrid automaton '" << ha.name << "'\n  state x = (";
  for (int i = 0; i < ha.StateDimension(); ++i)
    out << (i ? ", " : "") << ha.variables[i].name << (ha.variables[i].unit.empty() ? "" : " [" + ha.variables[i].unit + "]");
  out << ")\n  input u = (";
  for (int i = 0; i < ha.InputDimension(); ++i)
    out << (i ? ", " : "") << ha.inputs[i].name << " |<=" << ha.inputs[i].max
        << (ha.inputs[i].unit.empty() ? "" : " [" + ha.inputs[i].unit + "]");
  out << ")\n  locations:\n";
  for (const auto& z : ha.locations) {
    out << "    " << z.name << ": xdot = A x + B u + c with\n";
    std::ostringstream a, b;
    a << z.A.format(Eigen::IOFormat(4, 0, ", ", "; ", "", "", "[", "]"));
    b << z.B.format(Eigen::IOFormat(4, 0, ", ", "; ", "", "", "[", "]"));
    out << "      A = " << a.str() << "\n      B = " << b.str() << "\n      c = " << VectorText(z.c)
        << "\n      invariant " << VectorText(z.invariant.lo) << " .. " << VectorText(z.invariant.hi) << "\n";
    for (const auto& c : z.invariant_constraints) out << "      and " << ConstraintText(ha, c) << "\n";
  }
  out << "  transitions:\n";
  for (std::size_t t = 0; t < ha.transitions.size(); ++t) {
    const auto& tr = ha.transitions[t];
    out << "    " << ha.TransitionLabel(static_cast<int>(t)) << ": " << ha.locations[tr.from].name << " -> "
        << ha.locations[tr.to].name << ", guard: ";
    if (tr.guard_constraints.empty()) out << "the invariant";
    for (std::size_t i = 0; i < tr.guard_constraints.size(); ++i)
      out << (i ? " and " : "") << ConstraintText(ha, tr.guard_constraints[i]);
    for (const auto& action : tr.reset.actions) out << ", " << sim::ToString(action.verb) << " " << action.object;
    if (!tr.reset.map.isIdentity() || !tr.reset.offset.isZero()) out << ", affine reset";
    out << "\n";
  }
  out << "  task: from " << ha.locations[ha.task.initial_location].name << " at " << VectorText(ha.task.initial_state)
      << " to " << ha.locations[ha.task.final_location].name << " at " << VectorText(ha.task.final_set.Center())
      << " +- " << VectorText(0.5 * (ha.task.final_set.hi - ha.task.final_set.lo)) << "\n";
}

void PrintSubgoalAutomaton(std::ostream& out, const learning::SubgoalAutomaton& sga) {
  out << "subgoal automaton: " << sga.states.size() << " states, " << sga.edges.size() << " edges\n  states:";
  for (const auto& s : sga.states) out << " " << s.name;
  out << "\n  edges:\n";
  for (std::size_t s = 0; s < sga.states.size(); ++s) {
    if (sga.out_edges[s].empty()) continue;
    out << "    " << sga.states[s].name << " ->";
    for (int e : sga.out_edges[s]) out << " " << sga.states[sga.edges[e].to].name;
    out << "\n";
  }
}

void PrintValueTable(std::ostream& out, const learning::SubgoalAutomaton& sga,
                     const std::vector<std::vector<double>>& values, const std::vector<std::vector<int>>& sequences,
                     const std::vector<std::string>& headers) {
  out << std::left << std::setw(6) << "state";
  for (const auto& h : headers) out << std::right << std::setw(9) << h << std::setw(4) << "";
  out << "\n";
  for (std::size_t s = 0; s < sga.states.size(); ++s) {
    out << std::left << std::setw(6) << sga.states[s].name;
    for (std::size_t k = 0; k < values.size(); ++k) {
      std::ostringstream v;
      if (std::isinf(values[k][s])) v << "-inf";
      else v << std::fixed << std::setprecision(2) << (std::abs(values[k][s]) < 5e-3 ? 0.0 : values[k][s]);
      std::string index = "-";
      for (std::size_t i = 0; i < sequences[k].size(); ++i)
        if (sequences[k][i] == static_cast<int>(s)) index = std::to_string(i + 1);
      out << std::right << std::setw(9) << v.str() << std::setw(4) << index;
    }
    out << "\n";
  }
}

std::string SequenceText(const learning::SubgoalAutomaton& sga, const std::vector<int>& sequence) {
  return sequence.empty() ? "(none: sF unreachable)" : sga.SequenceNames(sequence);
}

}  // namespace anticipate::app
