#pragma once
// Every tunable of the hierarchical learner, with units and defaults. Two presets:
// PaperConfig() follows the paper's text and numbers wherever it gives them;
// DefaultConfig() is the configuration that solves reliably. Each deviation from
// the paper is one named switch below, documented in README.md ("Deviations").
#include <string>

namespace anticipate::learning {

struct LearnerConfig {
  std::string name = "default";

  // --- Upper layer (Alg. 1 and 3) ---
  // Which planner picks the sequence: "value_iteration" (the paper's Alg. 1),
  // "random" (a random simple SGA path) or "dirl" (shortest path, cost -log p).
  std::string planner = "value_iteration";
  double initial_reward = -0.1;   // SGA transition reward before any learning (Sec. 5)
  int max_iterations = 40;        // higher-layer iterations (Alg. 3 budget)
  double max_sim_seconds = 2e4;   // s of simulated experience (Alg. 3 budget)
  double failure_penalty = 1.0;   // subtracted from Eq. 8 when a subtask misses its subgoal
  int subgoal_samples = 4000;     // Eq. 9: uniform guard samples
  int subgoal_refine_steps = 24;  // Eq. 9: pattern-search halvings after sampling

  // --- Lower layer (Alg. 2, after Doya 2000) ---
  int trials = 10;                // N
  double trial_seconds = 10.0;    // P, s
  double time_step = 0.01;        // dt, s (Euler TD and the plant step)
  double tau = 5.0;               // discount time constant, s
  double eta = 0.02;              // learning rate: fraction of the TD error removed per step (Eq. 6 normalised by |dDelta/dw|^2)
  double nu = 0.01;               // control cost (Sec. 5)
  int rbf_centres = 8;            // Gaussian centres per state dimension of the invariant box
  double rbf_width = 1.0;         // sigma / centre spacing
  double rbf_cutoff = 3.0;        // centres farther than this many sigma are skipped
  bool rbf_normalised = true;     // normalised Gaussians (sum of features = 1)
  double reach_tolerance = 0.01;  // subgoal reached: |x - x_s|_inf <= this (state units)

  // --- Deviations from the paper (all false in PaperConfig) ---
  // V = V_model + RBF: V_model is the discounted LQR value of the location's linear
  // model for the quadratic reward; the RBF (trained by TD) learns the rest.
  bool model_prior = false;
  // Scales V_model's cost of error the location cannot remove (its uncontrollable part).
  double unremovable_weight = 1.0;
  // Trials after the first start from uniform states the location can reach from its
  // entry, instead of all from the entry.
  bool random_starts = false;
  // Greedy rollouts from the entry after every batch of `trials`; training stops at
  // the first that reaches (or at max_trials).
  bool train_until_reached = false;
  // Also a greedy rollout before any training: a value function that already reaches
  // (its model part, or what an earlier iteration learned) is not trained further.
  bool early_stopping = false;
  int max_trials = 10;
  // Eq. 9 candidates: guard ∩ {entry + span of what the location can move}, and the
  // subgoals of a new sequence are first set from its end backwards.
  bool reachable_candidates = false;
  // Skip learning a subtask whose subgoal the model says is out of reach from the
  // entry (farther than reach_tolerance from entry + reachable directions).
  bool skip_unreachable = false;
  // V and x_s kept per SGA edge (predecessor, state) rather than per state.
  bool per_edge = false;

  // Throws std::invalid_argument naming the field and value when out of range.
  void Validate() const;
};

LearnerConfig PaperConfig();
LearnerConfig DefaultConfig();

}  // namespace anticipate::learning
