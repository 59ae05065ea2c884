#include "learning/outcomes.h"

namespace anticipate::learning {

const char* ToString(SubtaskOutcome outcome) {
  switch (outcome) {
    case SubtaskOutcome::kReached: return "reached";
    case SubtaskOutcome::kTimeOut: return "not reached: time out";
    case SubtaskOutcome::kLeftInvariant: return "not reached: left invariant";
    case SubtaskOutcome::kNoCandidate: return "not reached: no reachable point in the guard";
    case SubtaskOutcome::kModelUnreachable: return "not reached: the model puts the subgoal out of reach";
    case SubtaskOutcome::kPlantRefused: return "not reached: the plant refused the transition";
    case SubtaskOutcome::kNoPlan: return "not reached: no plan of the model realises the rest of the sequence from here";
    case SubtaskOutcome::kNonFinite: return "not reached: the state became non-finite";
  }
  return "?";
}

SubtaskOutcome OutcomeOf(sim::RolloutEnd end) {
  switch (end) {
    case sim::RolloutEnd::kReached: return SubtaskOutcome::kReached;
    case sim::RolloutEnd::kLeftInvariant: return SubtaskOutcome::kLeftInvariant;
    case sim::RolloutEnd::kTimeOut:
    case sim::RolloutEnd::kStalled:  // only learning trials stall; P had not run out, the subgoal stopped coming nearer
      return SubtaskOutcome::kTimeOut;
    case sim::RolloutEnd::kNonFinite: return SubtaskOutcome::kNonFinite;
  }
  return SubtaskOutcome::kTimeOut;
}

}  // namespace anticipate::learning
