#pragma once
// The value function's settings: the RBF network Alg. 2 trains and the model prior
// it starts from; read by learning/value_function.cpp and learning/value_store.cpp.
#include <string>
#include <vector>

#include "learning/setting.h"

namespace anticipate::learning {

// The RBF layouts rbf.layout may name.
const std::vector<std::string>& RbfLayoutNames();
// What value.approximator may name: rbf_grid, random_features, auto.
const std::vector<std::string>& ApproximatorNames();

struct ValueSettings {
  bool per_edge = false;
  std::string approximator = "rbf_grid";
  bool target_feature = false;

  struct Rbf {
    int centres = 8;
    double width = 1.0;
    double cutoff = 3.0;
    bool normalised = true;
    std::string layout = "invariant";
    double margin = 0.25;
    int budget = 0;
    int budget_centres = 32;
    bool budget_coarse = false;
    template <class V>
    void Serialize(V& v) {
      v.Visit("centres", centres, "Gaussian centres per state dimension of the invariant box", "rbf_centres");
      v.Visit("budget", budget, "with > 0: per dimension as many centres as fit in this many Gaussians over the coordinates the grid covers (at least centres, at most budget_centres), so a grid over fewer coordinates (the model prior's movable ones) is finer; 0: centres in every dimension", "rbf_budget");
      v.Visit("budget_centres", budget_centres, "with budget > 0: the most centres per dimension it gives", "rbf_budget_centres");
      v.Visit("budget_coarse", budget_coarse, "with budget > 0: the grid of centres per dimension beside the budget's finer one, the two summed (the coarse grid generalises, the fine one resolves; layout = invariant)", "rbf_budget_coarse");
      v.Visit("width", width, "Gaussian sigma / centre spacing", "rbf_width");
      v.Visit("cutoff", cutoff, "centres farther than this many sigma are skipped", "rbf_cutoff");
      v.Visit("normalised", normalised, "normalised Gaussians (the features sum to 1)", "rbf_normalised");
      v.Visit("layout", layout, "where the Gaussian grid lies: invariant (the location's invariant box) or subtask (the box a subtask spans from its entry to its subgoal, widened by margin, on the coordinates its location moves; laid anew for each subtask, the learned V carried over)", "rbf_layout");
      v.Visit("margin", margin, "with layout = subtask: the box's widening on each side, in units of its span", "rbf_margin");
    }
  } rbf;

  struct RandomFeatures {
    int count = 256;
    double length_scale = 0.2;
    template <class V>
    void Serialize(V& v) {
      v.Visit("count", count, "random Fourier features D (plus a bias): one evaluation costs D x the coordinates, whatever their number", "random_features");
      v.Visit("length_scale", length_scale, "the features' length scale l (omega ~ N(0, 1/l^2)), in units of the invariant's extent per coordinate", "feature_length_scale");
    }
  } random_features;

  // approximator = auto: per location, the grid where it stays small enough.
  struct AutoChoice {
    int grid_limit = 32768;
    template <class V>
    void Serialize(V& v) {
      v.Visit("grid_limit", grid_limit, "the most Gaussians a location's grid may have (centres per dimension to the power of the coordinates it covers) before random features take its place", "grid_limit");
    }
  } auto_choice;

  struct ModelPrior {
    bool enabled = false;
    double unremovable_weight = 1.0;
    bool moving_targets = false;
    bool deviation_td = false;
    template <class V>
    void Serialize(V& v) {
      v.Visit("enabled", enabled, "V = V_model (discounted LQR value of the location's linear model) + RBF learned by TD", "model_prior");
      v.Visit("unremovable_weight", unremovable_weight, "weight of V_model's cost of error the location cannot remove", "unremovable_weight");
      v.Visit("deviation_td", deviation_td, "TD learns only what the plant does differently from the model: each TD error less the one V_model makes on the model's own step from the same state and input (RK4, as the analytic plant steps), so the learned part is the discounted sum of V_model's prediction errors along the plant's trajectory, 0 where the plant is the model (learning/td_deviation.h)", "deviation_td");
      v.Visit("moving_targets", moving_targets, "a subgoal the model cannot hold at rest (one with a velocity) is tracked along its own trajectory, and Eq. 7 adds the input that best holds it", "moving_targets");
    }
  } model_prior;

  template <class V>
  void Serialize(V& v) {
    v.Visit("per_edge", per_edge, "V and x_s per SGA edge (predecessor, state) rather than per state", "per_edge");
    v.Visit("approximator", approximator, "what V's learned part is made of: rbf_grid (the paper's Gaussians on a grid, cost exponential in the coordinates) or random_features (random Fourier features over the invariant, cost linear in them; learning/random_features.h), or auto (per location: rbf_grid where its grid has at most auto.grid_limit Gaussians, random_features beyond)", "approximator");
    v.Visit("target_feature", target_feature, "one more learned feature beside the approximator's: the subgoal's squared distance -|x - x_s|^2 over the learned coordinates (the reward's own shape, no dynamics), its weight from 0 like the others, so V can peak at x_s however coarse the approximator", "target_feature");
    v.Group("rbf", rbf);
    v.Group("random_features", random_features, "approximator", {"random_features", "auto"});
    v.Group("auto", auto_choice, "approximator", {"auto"});
    v.Group("model_prior", model_prior, "model_prior.enabled", {"true"});
  }
  void Validate() const;  // learning/value_function.cpp
};

}  // namespace anticipate::learning
