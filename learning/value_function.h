#pragma once
// The value function V of one subtask (reach target x_s in one location), the
// paper's reward (Sec. 5) and its value-gradient control law (Eq. 7):
//   r(x, u) = -|x - x_s|^2 - sum_i int_0^{u_i} nu tan(pi/2 v/umax_i) dv
//   u_i     = (2/pi) umax_i arctan((1/nu) (B^T dV/dx)_i)
// (with td.input_hold, B read as what an input held for a while does to the state:
// learning/linear_model.h HeldInputMap; B itself for a first-order location)
// V = V_model + RBF. V_model (only with config.value.model_prior.enabled) is the discounted LQR
// value of the location's linear model, -(x - x_s)' P (x - x_s), with the cost of
// error the location cannot remove scaled by config.value.model_prior.unremovable_weight; the RBF is
// then laid over the movable coordinates only (the others are constant in a trial).
// Without the prior, V is the RBF over all coordinates, as in the paper.
// config.value.approximator picks what the learned part is made of: the paper's grid
// of Gaussians (rbf_grid) or random Fourier features (random_features,
// learning/random_features.h), over the same coordinates; auto picks the grid where it
// has at most value.auto.grid_limit Gaussians, the features beyond.
//
// With config.value.model_prior.moving_targets, a target the model cannot hold at rest (its drift
// A x_s + B u + c stays non-zero for every admissible u, as for a subgoal with a
// velocity) is a moving target: V_model measures the error to the nearest point of
// the target's own upstream trajectory (the model's motion under the input u_ff that
// best holds it, up to trial_seconds back, inside the invariant), and Eq. 7 adds u_ff,
// so the closed loop runs onto that trajectory and is carried through x_s instead of
// settling short of it. A target the model can hold gets u_ff only.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "learning/learner_config.h"
#include "learning/rbf.h"
#include "sim/hybrid_automaton.h"

namespace anticipate::learning {

// The paper's reward r(x, u) above (Sec. 5, Eq. 4) for target x_s, input limits umax
// (input units, > 0) and control cost weight nu, per second: -|x - x_s|^2 (state units
// squared) or, with distance (td.reward = distance), -|x - x_s| (state units), less the
// control cost. ValueFunction::Reward is this; the Python environments (python/) reward
// with it too.
double Reward(const Vector& x, const Vector& u, const Vector& target, const Vector& input_limits, double nu,
              bool distance = false);
// What td.reward may name: quadratic, distance.
const std::vector<std::string>& RewardNames();

class ValueFunction {
 public:
  // Keeps a reference to `automaton`, which must outlive this object. `seed` draws
  // the random features (approximator = random_features or auto; the store derives it from
  // the run's seed); the grid of Gaussians draws nothing.
  ValueFunction(const sim::HybridAutomaton& automaton, int location, const LearnerConfig& config,
                std::uint64_t seed = 0);

  void SetTarget(const Vector& target);  // x_s; V_model follows at once, weights are kept
  // config.value.rbf.layout == "subtask": lays the grid over the box the subtask spans from
  // `entry` to the target (widened by rbf_margin of its span per side, within the
  // invariant), on the coordinates the location moves, so that the grid's resolution
  // follows the subtask rather than the location. What was learned carries over: each
  // new weight is the learned V at its centre. No-op for "invariant", for random
  // features, or where the box is the one the grid already covers. Needs a target.
  void LayOver(const Vector& entry);
  bool HasTarget() const { return has_target_; }
  const Vector& target() const { return target_; }
  int location() const { return location_; }
  const sim::HybridAutomaton& automaton() const { return automaton_; }
  // Number of learned weights: the approximator's, then (config.value.target_feature) the
  // target feature's.
  int RbfSize() const { return approximator_->Size() + (config_.value.target_feature ? 1 : 0); }
  // td.policy = gain_actor (learning/gain_actor.h): the actor's weights follow V's in
  // weights(), from ActorOffset() = RbfSize(), per input a block of FeatureCount() (the
  // approximator's size) where the approximator's features are local (the grid); 0 of
  // them otherwise.
  int ActorOffset() const { return RbfSize(); }
  int ActorSize() const;
  int FeatureCount() const { return approximator_->Size(); }
  // Eq. 7's bound per input (input units): the scene's, times InputScale().
  Vector InputBounds() const { return input_scale_ * limits_; }

  // V(x); dV/dx, the RBF features (dV/dw) and LearnedValue(x) where asked for, all
  // from one evaluation of the RBF.
  double Value(const Vector& x, Vector* gradient = nullptr, RbfFeatures* features = nullptr,
               double* learned = nullptr) const;
  // The part of V that TD learning sees: V without V_model's cost of error the
  // location cannot remove (constant along a trajectory of the model, so it carries
  // no TD information; in physics it only jitters).
  double LearnedValue(const Vector& x, RbfFeatures* features = nullptr) const;
  // V_model's part in LearnedValue (its removable part; 0 without the prior): what
  // value.model_prior.deviation_td measures the plant's deviation from the model with.
  double ModelValue(const Vector& x) const;
  // r(x, u) without the error the location cannot remove: the reward LearnedValue integrates.
  double LearnedReward(const Vector& x, const Vector& u) const;
  Vector Control(const Vector& x) const;                 // Eq. 7, within the input limits
  // The point V_model aims at from x: x_s, or for a moving target the nearest point
  // of its upstream trajectory (in V_model's metric).
  Vector AimPoint(const Vector& x) const;
  bool MovingTarget() const { return !orbit_.empty(); }
  const Vector& feedforward() const { return feedforward_; }  // u_ff, input units
  // Eq. 7 given dV/dx; `exploration` (one per input, where given) is added inside the
  // saturation (Doya 2000), so the input stays within its bound.
  Vector ControlFromGradient(const Vector& gradient, const Vector* exploration = nullptr) const;
  // config.trainer.model_refit: Eq. 7's bound times `scale` in (0, 1], the bound the refit
  // model leaves the location (learning/model_refit.h); 1 until a refit cuts it. The
  // holding input u_ff stays Eq. 7's output where dV/dx = 0 (clamped to 0.99 of the
  // cut bound); the reward keeps the scene's bounds, so V's meaning does not change.
  void SetInputScale(double scale);
  double InputScale() const { return input_scale_; }
  double Reward(const Vector& x, const Vector& u) const;  // r(x, u) (needs a target)

  // rbf_layout=subtask without the prior: the grid leaves out the coordinates the
  // location cannot move, and V has their part exactly: constant along a trial, their
  // error e costs -tau |e|^2 (the discounted integral of the reward's -|e|^2).
  bool ConstantCost() const { return constant_cost_; }

  // V's learned weights (RbfSize()), then the actor's (ActorSize()).
  Vector& weights() { return weights_; }
  const Vector& weights() const { return weights_; }

 private:
  const sim::HybridAutomaton& automaton_;
  int location_;
  LearnerConfig config_;
  // Immutable once made and shared by copies (a batch's trials); LayOver replaces a grid.
  std::shared_ptr<const Approximator> approximator_;
  std::vector<int> learned_dims_;  // the coordinates V's learned part covers (the target feature's)
  // The approximator's part of V(x), plus the target feature's where it is on.
  double LearnedPart(const Vector& x, Vector* gradient, RbfFeatures* features) const;
  Vector weights_;
  Matrix prior_;        // P of V_model (zero without the prior), removable part
  Matrix prior_stuck_;  // its part outside the reachable directions, weighted
  Matrix prior_total_;  // prior_ + prior_stuck_: the metric of a moving target's aim point
  Matrix stuck_;        // projector onto the directions the location cannot move
  Vector limits_;
  bool constant_cost_;  // ConstantCost(), fixed by the config: read on every TD step
  bool distance_reward_;  // td.reward = distance, fixed by the config: read on every TD step
  Matrix input_map_;      // what Eq. 7 reads as df/du: B, or with td.input_hold the held input's map
  double input_scale_ = 1.0;
  void UpdateDriveOffset();  // drive_offset_ from feedforward_ at the scaled bound
  Vector target_;
  bool has_target_ = false;
  Vector feedforward_;          // u_ff: zero unless config.value.model_prior.moving_targets
  Vector drive_offset_;         // tan(pi u_ff / (2 umax)): u_ff inside Eq. 7's saturation
  std::vector<Vector> orbit_;   // moving target: x_s and the states upstream of it, in order
};

}  // namespace anticipate::learning
