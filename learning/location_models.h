#pragma once
// What a run learns about each location's plant beyond the scene's linear model, with
// one owner (LocationModels, held by the Run) and one measurement (HeldRowMeter):
//   - the input-bound scale the model refit left (Eq. 7's bound times it; 1: as
//     modelled), consulted by the value function's greedy law;
//   - how far the plant was measured to move what the model holds constant (a carried
//     object's lag, a joint the location cannot move), per invariant constraint,
//     consulted by the sequence policy's margins (subgoals.sequence.measured_margins)
//     and, per trial, by the refit (model_refit.h).
// Both are recorded per subtask in the trace (SubtaskRecord::input_scale, held_drift).
#include <vector>

#include "sim/hybrid_automaton.h"

namespace anticipate::learning {

using sim::Matrix;
using sim::Vector;

// The rows a.x a location's measurement watches: its invariant constraints (in their
// order), then, with a goal, its coordinates (in theirs); each with its slab (for a
// coordinate, the goal's window target +- tolerance), and which of them the model
// holds constant (a orthogonal to what the location can move).
struct WatchedRows {
  std::vector<Vector> a;
  std::vector<double> lo, hi;
  std::vector<int> held;
  std::size_t constraints = 0;  // the first this many rows are the invariant's
  Vector jump;                  // half the invariant box's width per coordinate: a step past it is no motion
};
WatchedRows WatchRows(const sim::Location& location, const Vector& target = {}, const Vector& tolerance = {});

// The one rule: how far a held row moved in a trial is the largest |a.x - a.x(0)| over
// the states the trial's law saw and its last, x(0) the first of them (a plant may
// settle the state it was given), less what steps no drive makes added to it: a step
// across half the invariant's box in any coordinate (an angle wrapping round at
// +-pi) is a jump of the observation, not a drift.
class HeldRowMeter {
 public:
  explicit HeldRowMeter(WatchedRows rows);
  void See(const Vector& x);
  bool Started() const { return started_; }
  const WatchedRows& rows() const { return rows_; }
  const std::vector<double>& Start() const { return start_; }    // a.x(0) per row
  const std::vector<double>& Moved() const { return moved_; }    // per row; 0 for rows not held
  const std::vector<double>& Toward() const { return toward_; }  // a.x - a.x(0) where |.| was largest
  // Moved() for the invariant's constraints only (what the margins are sized by).
  std::vector<double> ConstraintDrift() const;

 private:
  WatchedRows rows_;
  bool started_ = false;
  std::vector<double> start_, moved_, toward_;
  std::vector<double> jumped_;  // per row: a.(step) summed over the jumps seen
  Vector last_;
};

// Per location: the refit's input-bound scale and the largest held-row drift measured.
class LocationModels {
 public:
  explicit LocationModels(const sim::HybridAutomaton& automaton);  // kept by reference
  const sim::Location& Model(int location) const { return automaton_.locations[location]; }
  // Eq. 7's bound scale in (0, 1]; 1 until a refit cuts it.
  double InputScale(int location) const { return input_scale_[location]; }
  // Keeps the smaller of the scale held and `scale` (a refit only ever cuts).
  void CutInputScale(int location, double scale);
  // Per location, per invariant constraint: the largest drift measured (empty until a
  // trial there measured one).
  const std::vector<std::vector<double>>& HeldDrift() const { return held_drift_; }
  // Takes a trial's ConstraintDrift() in `location`; true when any row's grew.
  bool ObserveDrift(int location, const std::vector<double>& drift);
  // Grows with every change of HeldDrift(): a consumer that caches what it derived
  // from the drift (the sequence policy's plan) compares it.
  long DriftVersion() const { return drift_version_; }

 private:
  const sim::HybridAutomaton& automaton_;
  std::vector<double> input_scale_;
  std::vector<std::vector<double>> held_drift_;
  long drift_version_ = 0;
};

}  // namespace anticipate::learning
