#pragma once
// How one subtask of a higher-layer iteration ended. Traces print ToString's text.
#include "sim/simulator.h"

namespace anticipate::learning {

enum class SubtaskOutcome {
  kReached,           // the execution reached the subgoal (and the plant took the transition)
  kTimeOut,           // the execution ran out of trial time
  kLeftInvariant,     // the execution left the location's invariant
  kNoCandidate,       // the subgoal policy found no point of the guard to aim at
  kModelUnreachable,  // the policy's model puts the subgoal out of reach from the entry
  kPlantRefused,      // reached, but the plant refused the transition
  kNoPlan,            // the sequence LP finds no way to realise the rest of the sequence from this entry
  kNonFinite,         // the plant's state became non-finite (in training or the execution): the run ends
};

// "reached", "not reached: time out", "not reached: left invariant",
// "not reached: no reachable point in the guard",
// "not reached: the model puts the subgoal out of reach",
// "not reached: the plant refused the transition",
// "not reached: no plan of the model realises the rest of the sequence from here".
const char* ToString(SubtaskOutcome outcome);

// The outcome of an execution that ended as `end`.
SubtaskOutcome OutcomeOf(sim::RolloutEnd end);

}  // namespace anticipate::learning
