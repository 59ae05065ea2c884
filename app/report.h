#pragma once
// Text output shared by the commands: the automaton, the SGA, Table 1 layouts.
#include <ostream>
#include <string>
#include <vector>

#include "learning/subgoal_automaton.h"
#include "sim/hybrid_automaton.h"

namespace anticipate::app {

void PrintAutomaton(std::ostream& out, const sim::HybridAutomaton& automaton);
void PrintSubgoalAutomaton(std::ostream& out, const learning::SubgoalAutomaton& sga);
// The paper's Table 1: one column per iteration, the value of every SGA state and
// next to it its index in that iteration's sequence ("-" if not in it).
void PrintValueTable(std::ostream& out, const learning::SubgoalAutomaton& sga,
                     const std::vector<std::vector<double>>& values,
                     const std::vector<std::vector<int>>& sequences, const std::vector<std::string>& headers);
std::string SequenceText(const learning::SubgoalAutomaton& sga, const std::vector<int>& sequence);
std::string VectorText(const sim::Vector& x, int precision = 4);

}  // namespace anticipate::app
