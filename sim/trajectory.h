#pragma once
// One recorded sample of a run: what the plant was doing at time t.
#include "sim/polytope.h"

namespace anticipate::sim {

struct TrajectoryPoint {
  double t;      // s since the start of the run
  int location;  // automaton location
  Vector x;      // state, state units
  Vector u;      // input applied over the step that follows (zero at the last point)
};

}  // namespace anticipate::sim
