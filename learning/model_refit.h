#pragma once
// Model refit from experience (config.trainer.model_refit, a deviation from the paper): what a
// trial measured of how the plant answers the inputs, fitted by least squares on its
// observed transitions, and the input bound that keeps what the model holds constant
// (a carried object's lag) inside the location's invariant.
//
// The linear model says x' = A x + B u + c: a velocity command is realised exactly and
// a combination a.x with a orthogonal to what the location can move stays where it is.
// A real drive realises G u (a calibration the model does not know), and a carried
// object trails the hand by an amount that grows with the speed. Per trial we fit
//   v     = pinv(B) (x' - A x - c)        the realised input (input units), per step
//   G_j   = max |v_j| / |u_j|             the realised gain of input j (where |u_j| is
//                                         at least a fifth of the bound in use)
//   a.x - a.x(0) = K v                    each held combination's response to the
//                                         motion (least squares through the origin)
// The same for each coordinate the location cannot move (the model holds it; a held
// joint the turning arm flings outward), whose room is the subtask's tolerance on it.
// The refit predicts a held combination at input bound s umax to move by
// sum_j |K_j| G_j s umax_j. The bound is cut to the s at which that is half the
// combination's room in its invariant slab (the same factor 2 as measured_margins).
#include <vector>

#include "learning/location_models.h"
#include "sim/hybrid_automaton.h"

namespace anticipate::learning {

using sim::Matrix;
using sim::Vector;

struct InputResponse {
  // Per input: the realised over the commanded input, largest over the trial (0: never
  // commanded enough to tell).
  Vector gain;
  // Per held row: the location's invariant constraints (in their order), then, with a
  // goal, its coordinates (in theirs). K, d(a.x)/dv (a.x's units per input unit), for
  // the rows the model holds constant and the trial moved; empty for the others.
  std::vector<Vector> sensitivity;
  // Per row: the room from the trial's start a.x(0) to the face of its slab on the
  // side the row moved toward (hi - a.x(0) or a.x(0) - lo); for a coordinate the slab
  // is the goal's window, target +- tolerance (a.x's units).
  std::vector<double> room;
  // Per row: how far it moved, by the trial's one measurement (HeldRowMeter: the
  // largest |a.x - a.x(0)|; a.x's units). Only a row that moved past its room is refit
  // from: a held row that stayed inside did not fail the trial, and what it moved may
  // have nothing to do with the drive (a released ball rolling on).
  std::vector<double> moved;
};

// A step whose realised input exceeds this many times its bound is a discontinuity
// of the observation (an angle wrapping round), not a drive: it is left out.
inline constexpr double kMaxRealisedGain = 20;

// Accumulates one trial's transitions in `location` (the model's A, B, c; inputs
// bounded by `limits` times `scale`) into the fit above, for the `rows` the trial's
// HeldRowMeter watches (location_models.h; the coordinate rows only with a goal).
class InputResponseFit {
 public:
  InputResponseFit(const sim::Location& location, const Vector& limits, double scale, const WatchedRows& rows);
  // One control step of dt seconds from x with input u to next.
  void Add(const Vector& x, const Vector& u, const Vector& next, double dt);
  // The fit, with how far each row moved and its room from `meter` (the same trial's).
  InputResponse Result(const HeldRowMeter& meter) const;

 private:
  const sim::Location& location_;
  Vector limits_;
  std::vector<Vector> rows_;  // a of every row: constraints, then coordinates
  std::vector<int> held_;     // rows a.x the model holds constant
  Vector threshold_;  // |u_j| at least this to measure G_j
  Matrix pinv_b_;
  std::vector<double> y_;  // a.x - a.x(0), summed over accepted steps (the regression's data)
  Vector gain_;
  Matrix vv_;               // sum v v'
  std::vector<Vector> vy_;  // per held row: sum v (a.x - a.x(0))
  long samples_ = 0;
};

// The input-bound scale in (0, 1] after a trial that failed measured `response`: the
// smaller of `scale` and the largest s at which every held row that moved past its
// room is predicted to move at most half of it; never below kMinInputScale.
// Unchanged where the response tells nothing (no held row moved past its room).
inline constexpr double kMinInputScale = 0.05;
double RefitInputScale(const InputResponse& response, const Vector& limits, double scale);

}  // namespace anticipate::learning
