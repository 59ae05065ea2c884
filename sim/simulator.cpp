#include "sim/simulator.h"

namespace anticipate::sim {

const char* ToString(RolloutEnd end) {
  switch (end) {
    case RolloutEnd::kReached: return "reached";
    case RolloutEnd::kLeftInvariant: return "left invariant";
    case RolloutEnd::kTimeOut: return "time out";
    case RolloutEnd::kNonFinite: return "non-finite state";
    case RolloutEnd::kStalled: return "stalled";
  }
  return "?";
}

}  // namespace anticipate::sim
