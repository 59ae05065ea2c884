#include "learning/value_function.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

#include "learning/gain_actor.h"
#include "learning/linear_model.h"
#include "learning/random_features.h"

namespace anticipate::learning {
namespace {

std::vector<int> RbfDimensions(const sim::Location& z, const LearnerConfig& config, int n) {
  if (config.value.model_prior.enabled) {
    std::vector<int> dims = MovableCoordinates(z);
    if (!dims.empty()) return dims;
  }
  std::vector<int> all(n);
  std::iota(all.begin(), all.end(), 0);
  return all;
}

// Centres per dimension of a grid over `d` coordinates: rbf.centres, or with a budget
// as many as fit in it (floor(budget^(1/d)), within rbf.centres..rbf.budget_centres).
int CentresPerDimension(const LearnerConfig& c, std::size_t d) {
  const int centres = c.value.rbf.centres, budget = c.value.rbf.budget;
  if (budget <= 0 || d == 0) return centres;
  const int fit = static_cast<int>(std::floor(std::pow(static_cast<double>(budget), 1.0 / static_cast<double>(d)) + 1e-9));
  return std::clamp(fit, centres, std::max(centres, c.value.rbf.budget_centres));
}

RbfGridConfig GridOf(const LearnerConfig& c, std::size_t d) {
  return {CentresPerDimension(c, d), c.value.rbf.width, c.value.rbf.cutoff, c.value.rbf.normalised};
}

std::shared_ptr<const Approximator> MakeApproximator(const sim::HybridAutomaton& ha, int location,
                                                     const LearnerConfig& config, std::uint64_t seed) {
  const sim::Location& z = ha.locations.at(location);
  std::vector<int> dims = RbfDimensions(z, config, ha.StateDimension());
  const RbfGridConfig grid = GridOf(config, dims.size());
  // auto: the grid's cost grows as centres^d, the features' as d; the limit says where
  // the grid stops paying for its resolution.
  const bool grid_fits = std::pow(static_cast<double>(grid.centres), static_cast<double>(dims.size())) <=
                         static_cast<double>(config.value.auto_choice.grid_limit);
  if (config.value.approximator == "rbf_grid" || (config.value.approximator == "auto" && grid_fits)) {
    if (!config.value.rbf.budget_coarse || grid.centres == config.value.rbf.centres)
      return std::make_shared<const RbfNetwork>(z.invariant, std::move(dims), grid);
    RbfGridConfig coarse = grid;
    coarse.centres = config.value.rbf.centres;
    return std::make_shared<const RbfSum>(std::vector<std::shared_ptr<const RbfNetwork>>{
        std::make_shared<const RbfNetwork>(z.invariant, dims, coarse),
        std::make_shared<const RbfNetwork>(z.invariant, dims, grid)});
  }
  const auto& f = config.value.random_features;
  return std::make_shared<const RandomFeatures>(z.invariant, std::move(dims), f.count, f.length_scale, seed);
}

}  // namespace

ValueFunction::ValueFunction(const sim::HybridAutomaton& ha, int location, const LearnerConfig& config,
                             std::uint64_t seed)
    : automaton_(ha),
      location_(location),
      config_(config),
      approximator_(MakeApproximator(ha, location, config, seed)),
      learned_dims_(RbfDimensions(ha.locations.at(location), config, ha.StateDimension())),
      weights_(Vector::Zero(RbfSize() + ActorSize())),
      limits_(ha.InputLimits()),
      constant_cost_(!config.value.model_prior.enabled && config.value.rbf.layout == "subtask"),
      distance_reward_(config.td.reward == "distance"),
      input_map_(HeldInputMap(ha.locations.at(location), ha.InputLimits(), config.td.input_hold)) {
  if (!input_map_.allFinite())  // an unstable flow held past what a double holds
    throw SettingError("td.input_hold", "learner setting 'td.input_hold' = " + std::to_string(config.td.input_hold) +
                                            " holds location " + ha.locations.at(location).name +
                                            "'s input so long that its effect overflows");
  const int n = ha.StateDimension();
  prior_ = Matrix::Zero(n, n);
  prior_stuck_ = Matrix::Zero(n, n);
  {
    const Matrix basis = ReachableBasis(ha.locations[location]);
    stuck_ = Matrix::Identity(n, n) - basis * basis.transpose();
  }
  if (config.value.model_prior.enabled) {
    const sim::Location& z = ha.locations[location];
    // The control cost's quadratic part: int_0^u nu tan(pi v / (2 umax)) dv ~ nu pi u^2 / (4 umax).
    Matrix R = Matrix::Zero(ha.InputDimension(), ha.InputDimension());
    for (int i = 0; i < ha.InputDimension(); ++i) R(i, i) = config.td.nu * std::numbers::pi / (4.0 * limits_[i]);
    prior_ = DiscountedLqr(z.A, z.B, Matrix::Identity(n, n), R, config.td.tau);
    // Split off (and weight) the cost of error outside the reachable directions; the
    // split is exact where A = 0, as in every paper location.
    prior_stuck_ = stuck_ * prior_ * stuck_;
    prior_ -= prior_stuck_;
    prior_stuck_ *= config.value.model_prior.unremovable_weight;
  }
  prior_total_ = prior_ + prior_stuck_;
  // With the constant cost, V has the error of what the location cannot move exactly:
  // the target feature must not count it again.
  if (constant_cost_) {
    std::vector<int> moved = MovableCoordinates(ha.locations[location]);
    if (!moved.empty()) learned_dims_ = std::move(moved);
  }
}

void ValueFunction::SetTarget(const Vector& target) {
  target_ = target;
  has_target_ = true;
  const int m = static_cast<int>(limits_.size());
  feedforward_ = Vector::Zero(m);
  drive_offset_ = Vector::Zero(m);
  orbit_.clear();
  if (!config_.value.model_prior.enabled || !config_.value.model_prior.moving_targets) return;
  const sim::Location& z = automaton_.locations[location_];
  feedforward_ = HoldingInput(z, target, limits_);
  UpdateDriveOffset();
  const auto flow = [&](const Vector& y) { return Vector(z.A * y + z.B * feedforward_ + z.c); };
  const double scale = 1.0 + target.lpNorm<Eigen::Infinity>();
  if (flow(target).lpNorm<Eigen::Infinity>() <= 1e-12 * scale) return;  // held at rest: no motion to track
  // The trajectory that arrives at x_s, integrated backwards (RK4) while it stays in
  // the invariant: arriving from outside the location is no way to reach x_s.
  const sim::Polytope invariant = z.InvariantSet();
  const int points = 200;
  const double h = config_.trainer.trial_seconds / points;
  Vector y = target;
  orbit_.push_back(y);
  for (int k = 0; k < points; ++k) {
    const Vector k1 = -flow(y);
    const Vector k2 = -flow(y + 0.5 * h * k1);
    const Vector k3 = -flow(y + 0.5 * h * k2);
    const Vector k4 = -flow(y + h * k3);
    y += (h / 6.0) * (k1 + 2 * k2 + 2 * k3 + k4);
    if (!y.allFinite() || !invariant.Contains(y)) break;
    orbit_.push_back(y);
  }
  if (orbit_.size() < 2) orbit_.clear();  // x_s at the invariant's upstream face: aim at it as a point
}

void ValueFunction::LayOver(const Vector& entry) {
  // Only a grid is laid anew (Validate refuses the subtask layout for other approximators).
  const auto* grid = dynamic_cast<const RbfNetwork*>(approximator_.get());
  if (config_.value.rbf.layout != "subtask" || !has_target_ || !grid) return;
  const sim::Location& z = automaton_.locations[location_];
  const sim::Box& invariant = z.invariant;
  std::vector<int> moved = MovableCoordinates(z);
  if (moved.empty()) moved = grid->dims();
  // A coordinate the subtask need not move still gets some room: the policy holds it
  // against what the other inputs do to it.
  double widest = 0;
  for (int k : moved) widest = std::max(widest, std::abs(target_[k] - entry[k]));
  const int n = CentresPerDimension(config_, moved.size());
  std::vector<int> dims, count;
  std::vector<double> origin, spacing;
  for (int k : moved) {
    const double a = std::min(entry[k], target_[k]), b = std::max(entry[k], target_[k]);
    const double span = std::max({b - a, 0.25 * widest, 10 * config_.trainer.reach_tolerance});
    const double pad = 0.5 * (span - (b - a)) + config_.value.rbf.margin * span;
    const double lo = std::max(invariant.lo[k], a - pad), hi = std::min(invariant.hi[k], b + pad);
    if (!(hi > lo)) continue;
    dims.push_back(k);
    origin.push_back(lo);
    spacing.push_back((hi - lo) / (n - 1));
    count.push_back(n);
  }
  if (dims.empty()) return;
  auto laid = std::make_shared<const RbfNetwork>(dims, origin, spacing, count, GridOf(config_, dims.size()));
  if (grid->SameGrid(*laid)) return;
  const int extra = RbfSize() - grid->Size();  // the target feature's weight
  const int inputs = ActorSize() / grid->Size();
  Vector w(laid->Size() + extra + inputs * laid->Size());
  for (int k = 0; k < laid->Size(); ++k)
    w[k] = grid->Evaluate(weights_, laid->CentrePoint(k, target_), nullptr, nullptr);
  w.segment(laid->Size(), extra) = weights_.segment(grid->Size(), extra);
  // The actor's log-gains carry over as V does: each new weight is A_i at its centre.
  for (int i = 0; i < inputs; ++i) {
    const Vector old = weights_.segment(grid->Size() + extra + i * grid->Size(), grid->Size());
    for (int k = 0; k < laid->Size(); ++k)
      w[laid->Size() + extra + i * laid->Size() + k] = grid->Evaluate(old, laid->CentrePoint(k, target_), nullptr, nullptr);
  }
  approximator_ = std::move(laid);
  weights_ = std::move(w);
}

int ValueFunction::ActorSize() const {
  // The actor needs local features: on features that span the invariant, every step's
  // credit moves the gain everywhere (measured: arm3dof's test 0-9 on random features,
  // 0/10 with the actor against 10/10 without), so it stays off there.
  const bool acts = GainActorOn(config_.td) && approximator_->Local();
  return acts ? automaton_.InputDimension() * approximator_->Size() : 0;
}

Vector ValueFunction::AimPoint(const Vector& x) const {
  if (orbit_.empty()) return target_;
  const Matrix& P = prior_total_;
  const auto cost = [&](const Vector& y) { const Vector e = x - y; return e.dot(P * e); };
  std::size_t best = 0;
  double best_cost = cost(orbit_[0]);
  for (std::size_t k = 1; k < orbit_.size(); ++k) {
    const double c = cost(orbit_[k]);
    if (c < best_cost) best = k, best_cost = c;
  }
  // Refine on the two segments beside the nearest knot (projection in P's metric).
  Vector aim = orbit_[best];
  for (const std::size_t other : {best == 0 ? best : best - 1, std::min(best + 1, orbit_.size() - 1)}) {
    if (other == best) continue;
    const Vector d = orbit_[other] - orbit_[best];
    const double dd = d.dot(P * d);
    if (dd <= 0) continue;
    const double lambda = std::clamp(d.dot(P * (x - orbit_[best])) / dd, 0.0, 1.0);
    const Vector candidate = orbit_[best] + lambda * d;
    const double c = cost(candidate);
    if (c < best_cost) best_cost = c, aim = candidate;
  }
  return aim;
}

double ValueFunction::LearnedPart(const Vector& x, Vector* gradient, RbfFeatures* features) const {
  double value = approximator_->Evaluate(weights_, x, gradient, features);
  if (!config_.value.target_feature) return value;
  // -|x - x_s|^2 over the learned coordinates; before a target it is 0 (nothing to peak at).
  const int index = approximator_->Size();
  double phi = 0;
  if (has_target_)
    for (int k : learned_dims_) phi -= (x[k] - target_[k]) * (x[k] - target_[k]);
  const double w = weights_[index];
  value += w * phi;
  if (gradient && has_target_)
    for (int k : learned_dims_) (*gradient)[k] -= 2.0 * w * (x[k] - target_[k]);
  if (features) {
    features->index.push_back(index);
    features->value.push_back(phi);
  }
  return value;
}

double ValueFunction::Value(const Vector& x, Vector* gradient, RbfFeatures* features, double* learned) const {
  const double rbf = LearnedPart(x, gradient, features);
  double value = rbf;
  if (learned) *learned = rbf;
  if (config_.value.model_prior.enabled && has_target_) {
    // The gradient below is exact for a moving target too: the aim point minimises
    // the cost over the trajectory (envelope theorem).
    const Vector e = x - AimPoint(x);
    const Vector removable = prior_ * e;
    const Vector pe = removable + prior_stuck_ * e;
    value -= e.dot(pe);
    if (gradient) *gradient -= 2.0 * pe;
    if (learned) *learned -= e.dot(removable);
  } else if (ConstantCost() && has_target_) {
    const Vector stuck = stuck_ * (x - target_);
    value -= config_.td.tau * stuck.squaredNorm();
    if (gradient) *gradient -= 2.0 * config_.td.tau * stuck;
  }
  return value;
}

double ValueFunction::LearnedValue(const Vector& x, RbfFeatures* features) const {
  return LearnedPart(x, nullptr, features) + ModelValue(x);
}

double ValueFunction::ModelValue(const Vector& x) const {
  if (!config_.value.model_prior.enabled || !has_target_) return 0.0;
  const Vector e = x - AimPoint(x);
  return -e.dot(prior_ * e);
}

double ValueFunction::LearnedReward(const Vector& x, const Vector& u) const {
  if (!config_.value.model_prior.enabled && !ConstantCost()) return Reward(x, u);
  return Reward(x, u) + (stuck_ * (x - target_)).squaredNorm();
}

Vector ValueFunction::Control(const Vector& x) const {
  Vector gradient;  // per call: Control is const and may run on several threads
  Value(x, &gradient, nullptr);
  return ControlFromGradient(gradient);
}

Vector ValueFunction::ControlFromGradient(const Vector& gradient, const Vector* exploration) const {
  const Vector drive = input_map_.transpose() * gradient;
  Vector u(drive.size());
  for (int i = 0; i < u.size(); ++i) {
    const double offset = drive_offset_.size() ? drive_offset_[i] : 0.0;  // u = u_ff where dV/dx = 0
    const double noise = exploration ? (*exploration)[i] : 0.0;
    u[i] = (2.0 / std::numbers::pi) * input_scale_ * limits_[i] * std::atan(drive[i] / config_.td.nu + offset + noise);
  }
  return u;
}

void ValueFunction::SetInputScale(double scale) {
  if (!(scale > 0 && scale <= 1)) throw std::invalid_argument("ValueFunction: input scale must be in (0, 1]");
  input_scale_ = scale;
  UpdateDriveOffset();
}

void ValueFunction::UpdateDriveOffset() {
  // Eq. 7 gives u_ff where dV/dx = 0 at the scaled bound too (as near it as 0.99 of
  // that bound allows, where u_ff no longer fits under it).
  if (drive_offset_.size() != feedforward_.size()) return;  // no target yet
  for (int i = 0; i < feedforward_.size(); ++i) {
    const double bound = input_scale_ * limits_[i];
    const double u = std::clamp(feedforward_[i], -0.99 * bound, 0.99 * bound);
    drive_offset_[i] = std::tan(0.5 * std::numbers::pi * u / bound);
  }
}

double Reward(const Vector& x, const Vector& u, const Vector& target, const Vector& limits, double nu, bool distance) {
  double control_cost = 0;
  for (int i = 0; i < u.size(); ++i) {
    // int_0^u nu tan(a v) dv = -nu ln(cos(a u)) / a, a = pi / (2 umax).
    const double a = std::numbers::pi / (2.0 * limits[i]);
    const double c = std::cos(std::min(std::abs(u[i]) * a, 0.5 * std::numbers::pi - 1e-9));
    control_cost += -nu * std::log(c) / a;
  }
  return -(distance ? (x - target).norm() : (x - target).squaredNorm()) - control_cost;
}

double ValueFunction::Reward(const Vector& x, const Vector& u) const {
  return learning::Reward(x, u, target_, limits_, config_.td.nu, distance_reward_);
}

const std::vector<std::string>& RewardNames() {
  static const std::vector<std::string> names = {"quadratic", "distance"};
  return names;
}

const std::vector<std::string>& ApproximatorNames() {
  static const std::vector<std::string> names = {"rbf_grid", "random_features", "auto"};
  return names;
}

const std::vector<std::string>& RbfLayoutNames() {
  static const std::vector<std::string> names = {"invariant", "subtask"};
  return names;
}

void ValueSettings::Validate() const {
  auto in = [](double v, double lo, double hi) { return v >= lo && v <= hi; };  // false for NaN
  RequireSetting(rbf.centres >= 2 && rbf.centres <= RbfNetwork::kMaxCentres, "value.rbf.centres", rbf.centres, "2..64");
  RequireSetting(rbf.budget >= 0 && rbf.budget <= 1 << 24, "value.rbf.budget", rbf.budget, "0..16777216 Gaussians (0: off)");
  RequireSetting(rbf.budget_centres >= 2 && rbf.budget_centres <= RbfNetwork::kMaxCentres, "value.rbf.budget_centres",
                 rbf.budget_centres, "2..64");
  if (rbf.budget_coarse && rbf.layout != "invariant")
    throw SettingError("value.rbf.budget_coarse", "learner setting 'value.rbf.budget_coarse' sums two grids over the invariant: it needs 'value.rbf.layout' = invariant, not " + rbf.layout);
  RequireSetting(in(rbf.width, 1e-3, 1e3), "value.rbf.width", rbf.width, "1e-3..1e3 centre spacings");
  RequireSetting(in(rbf.cutoff, 1, 1e3), "value.rbf.cutoff", rbf.cutoff, "1..1e3 sigma");
  RequireChoice("value.rbf.layout", rbf.layout, RbfLayoutNames());
  RequireSetting(in(rbf.margin, 0, 10), "value.rbf.margin", rbf.margin, "0..10 spans");
  RequireChoice("value.approximator", approximator, ApproximatorNames());
  RequireSetting(random_features.count >= 1 && random_features.count <= 1 << 16, "value.random_features.count",
                 random_features.count, "1..65536");
  RequireSetting(in(random_features.length_scale, 1e-3, 1e3), "value.random_features.length_scale",
                 random_features.length_scale, "1e-3..1e3 invariant extents");
  RequireSetting(auto_choice.grid_limit >= 1 && auto_choice.grid_limit <= 1 << 24, "value.auto.grid_limit",
                 auto_choice.grid_limit, "1..16777216 Gaussians");
  if (approximator != "rbf_grid" && rbf.layout != "invariant")
    throw SettingError("value.rbf.layout", "learner setting 'value.rbf.layout' = " + rbf.layout +
                                               " lays a grid of Gaussians: it needs 'value.approximator' = rbf_grid, not " +
                                               approximator);
  RequireSetting(in(model_prior.unremovable_weight, 0, 1e6) && model_prior.unremovable_weight > 0,
                 "value.model_prior.unremovable_weight", model_prior.unremovable_weight, "0 < w <= 1e6");
}

}  // namespace anticipate::learning
