#pragma once
// The readers of a run folder that `render` uses, as plain functions of the text
// (`origin` names it in messages), so that they can be tested and fuzzed alone.
// Every number is checked: finite, in range, the whole cell read; errors are
// std::runtime_error "origin:line:column: field: message".
#include <cstddef>
#include <string>
#include <vector>

#include "sim/hybrid_automaton.h"
#include "sim/trajectory.h"

namespace anticipate::app {

// Times in a trajectory.csv: seconds of simulated time, within [0, kMaxTrajectorySeconds].
inline constexpr double kMaxTrajectorySeconds = 1e6;

// A trajectory.csv as `solve` writes it for `automaton`: the header
// "t,location,<variables>,<inputs>", then one row per point. Times are finite, in
// [0, kMaxTrajectorySeconds] and never decrease; every state and input is finite;
// locations are the automaton's. At least one row.
std::vector<sim::TrajectoryPoint> ParseTrajectory(const std::string& text, const std::string& origin,
                                                  const sim::HybridAutomaton& automaton);

// What render needs from a summary.json: the scene reference as given to `solve`
// and, for a scene file, its absolute path ("" when absent: family instances, chainN,
// runs written before the field existed).
struct SummaryScene {
  std::string scene;
  std::string scene_file;
};
SummaryScene ParseSummaryScene(const std::string& text, const std::string& origin);

// The whole of a regular file of at most `max_bytes`. Throws std::runtime_error
// naming the path (missing, not a regular file, too large, unreadable).
std::string ReadRunFile(const std::string& path, std::size_t max_bytes);

}  // namespace anticipate::app
