#pragma once
// td.policy = gain_actor: the actor-critic architecture the paper names beside the
// value-gradient law (Sec. 3.2: "the feedback mapping mu is approximated by a function
// approximator and is learned online"), in the form of a learned gain on Eq. 7:
//   u_i = clamp(exp(A_i(x) + sigma m_i(t)) u7_i(x), -bound_i, bound_i),
// u7 Eq. 7's input, A_i(x) = sum_k a_ik phi_k(x) on V's own features (the critic's
// approximator), a = 0 at first (so it starts as Eq. 7), and Doya's (2000) actor rule
//   a_ik += eta delta(t) dt m_i(t) phi_k(x(t - dt)),
// delta the TD error of Eq. 5 and m_i the log-gain's exploration as realised (what the
// bound's clamp left of it). Eq. 7 keeps the direction and where the input falls to 0
// (V's maximum); the gain learns how hard to drive, which Eq. 7 cannot where the plant
// punishes a speed the model does not know of (a drive that runs faster than
// commanded trails a carried ball out of its band) and V over the positions cannot
// see it.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "learning/approximator.h"
#include "learning/td_settings.h"

namespace anticipate::learning {

// What td.policy may name: value_gradient, gain_actor.
const std::vector<std::string>& PolicyNames();
// td.policy = gain_actor: the actor drives (where V's features are local).
bool GainActorOn(const TdSettings& td);
// ... and its learning trials explore the gain, so each needs a noise seed.
bool GainActorExplores(const TdSettings& td);

// One trial's actor: its noise and what the last input realised of it. The weights
// live in the value function's weight vector (ValueFunction::ActorOffset(): per input a
// block of `features` weights, in input order), so batches, the kept best weights and
// the carry to a new grid treat them as V's.
class GainActor {
 public:
  // `features`: the approximator's size (indices of phi at or above it, as the target
  // feature's, are not the actor's). `explore`: this trial explores the gain, its
  // noise from `seed`.
  GainActor(const TdSettings& td, int inputs, int features, int offset, bool explore, std::uint64_t seed);

  // Eq. 7's input `u` (within `bounds`, input units) times the gain at features `phi`
  // of the state, clamped to the bounds; advances the noise by one control step.
  void Apply(const Vector& weights, const RbfFeatures& phi, const Vector& bounds, Vector& u);
  // The actor rule for the step from the state Apply last saw (features `phi`), with
  // that step's TD error `delta` (V units per s). A no-op on a trial that does not
  // explore.
  void Learn(Vector& weights, double delta, const RbfFeatures& phi) const;
  // The log-gain A_i(x) at features `phi` (no noise).
  double LogGain(const Vector& weights, const RbfFeatures& phi, int input) const;

 private:
  double eta_, sigma_, dt_, hold_, fresh_;
  int inputs_, features_, offset_;
  bool explore_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Vector noise_;     // m(t), unit variance
  Vector realised_;  // the log-gain perturbation the last Apply realised, per input
};

}  // namespace anticipate::learning
