#pragma once
// The value function's settings: the RBF network Alg. 2 trains and the model prior
// it starts from; read by learning/value_function.cpp and learning/value_store.cpp.
#include <string>
#include <vector>

#include "learning/setting.h"

namespace anticipate::learning {

// The RBF layouts rbf.layout may name.
const std::vector<std::string>& RbfLayoutNames();

struct ValueSettings {
  bool per_edge = false;

  struct Rbf {
    int centres = 8;
    double width = 1.0;
    double cutoff = 3.0;
    bool normalised = true;
    std::string layout = "invariant";
    double margin = 0.25;
    template <class V>
    void Serialize(V& v) {
      v.Visit("centres", centres, "Gaussian centres per state dimension of the invariant box", "rbf_centres");
      v.Visit("width", width, "Gaussian sigma / centre spacing", "rbf_width");
      v.Visit("cutoff", cutoff, "centres farther than this many sigma are skipped", "rbf_cutoff");
      v.Visit("normalised", normalised, "normalised Gaussians (the features sum to 1)", "rbf_normalised");
      v.Visit("layout", layout, "where the Gaussian grid lies: invariant (the location's invariant box) or subtask (the box a subtask spans from its entry to its subgoal, widened by margin, on the coordinates its location moves; laid anew for each subtask, the learned V carried over)", "rbf_layout");
      v.Visit("margin", margin, "with layout = subtask: the box's widening on each side, in units of its span", "rbf_margin");
    }
  } rbf;

  struct ModelPrior {
    bool enabled = false;
    double unremovable_weight = 1.0;
    bool moving_targets = false;
    template <class V>
    void Serialize(V& v) {
      v.Visit("enabled", enabled, "V = V_model (discounted LQR value of the location's linear model) + RBF learned by TD", "model_prior");
      v.Visit("unremovable_weight", unremovable_weight, "weight of V_model's cost of error the location cannot remove", "unremovable_weight");
      v.Visit("moving_targets", moving_targets, "a subgoal the model cannot hold at rest (one with a velocity) is tracked along its own trajectory, and Eq. 7 adds the input that best holds it", "moving_targets");
    }
  } model_prior;

  template <class V>
  void Serialize(V& v) {
    v.Visit("per_edge", per_edge, "V and x_s per SGA edge (predecessor, state) rather than per state", "per_edge");
    v.Group("rbf", rbf);
    v.Group("model_prior", model_prior, "model_prior.enabled", {"true"});
  }
  void Validate() const;  // learning/value_function.cpp
};

}  // namespace anticipate::learning
