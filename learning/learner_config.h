#pragma once
// Every tunable of the hierarchical learner, with units and defaults. Two presets:
// PaperConfig() follows the paper's text and numbers wherever it gives them;
// DefaultConfig() is the configuration that solves reliably. Each deviation from
// the paper is one named switch below, documented in docs/deviations.md.
#include <stdexcept>
#include <string>
#include <vector>

namespace anticipate::learning {

// The names of the upper layers (planners) a config may name, in one place; the
// upper-layer registry uses the same names.
const std::vector<std::string>& PlannerNames();
// The RBF layouts rbf_layout may name.
const std::vector<std::string>& RbfLayoutNames();

// A setting out of range (LearnerConfig::Validate), naming it: a scene file's message
// is then at the setting's own line and field.
class SettingError : public std::invalid_argument {
 public:
  SettingError(std::string setting, const std::string& what)
      : std::invalid_argument(what), setting_(std::move(setting)) {}
  const std::string& setting() const { return setting_; }

 private:
  std::string setting_;
};

// The meaning and unit of each setting is its doc text in Serialize below.
struct LearnerConfig {
  std::string name = "default";  // which preset this is (PresetNames()); not a setting

  // --- Upper layer (Alg. 1 and 3) ---
  std::string planner = "value_iteration";
  double initial_reward = -0.1;
  int max_iterations = 40;
  double max_sim_seconds = 2e4;
  double failure_penalty = 1.0;
  int subgoal_samples = 4000;
  int subgoal_refine_steps = 24;

  // --- Lower layer (Alg. 2, after Doya 2000) ---
  int trials = 10;
  double trial_seconds = 10.0;
  double time_step = 0.01;
  double tau = 5.0;
  double eta = 0.02;
  double nu = 0.01;
  int rbf_centres = 8;
  double rbf_width = 1.0;
  double rbf_cutoff = 3.0;
  bool rbf_normalised = true;
  std::string rbf_layout = "invariant";  // where the grid lies: "invariant" or "subtask" (RbfLayoutNames)
  double rbf_margin = 0.25;              // "subtask": the box's widening per side, in spans
  double reach_tolerance = 0.01;

  // --- Deviations from the paper (all off in PaperConfig; docs/deviations.md) ---
  bool model_prior = false;
  double unremovable_weight = 1.0;
  bool random_starts = false;
  bool train_until_reached = false;
  bool early_stopping = false;
  int max_trials = 10;
  bool reachable_candidates = false;
  bool skip_unreachable = false;
  bool per_edge = false;
  // Anticipation over the whole sequence (docs/deviations.md):
  bool model_routes = false;       // plan only SGA routes the linear model can realise; none: infeasible
  bool sequence_subgoals = false;  // all subgoals of a sequence at once by the sequence LP, from the entry
  int subgoal_candidates = 16;     // Eq. 9 candidates the sequence policy ranks by V_next
  bool repeated_failures = false;  // failure penalties grow with repeated failures, per edge and per route
  bool moving_targets = false;     // V_model and Eq. 7 track a target the model cannot hold at rest
  bool measured_margins = false;   // next-invariant margins at least twice the plant's measured deviation
  bool keep_best = false;          // training ends with the weights of its best greedy rollout
  bool model_refit = false;        // a failed greedy rollout refits the drive's gain and what it moves of what the model holds; the bound is cut to match
  bool parallel_batches = false;   // a batch's trials all learn from its starting weights, each on a fresh plant; changes summed
  bool td_learning = true;         // false: no TD trials, every subtask runs V's greedy law as it is (an ablation)

  // Every setting, named once with its doc text (and unit): the YAML reader, Settings(),
  // SetSetting() and the table in docs/deviations.md all walk this list. `a.Visit(name, field, doc)`
  // is called once per setting, in this order, with `field` a (const) reference to a
  // bool, int, double or std::string member.
  template <class Archive>
  void Serialize(Archive& a) { SerializeFields(*this, a); }
  template <class Archive>
  void Serialize(Archive& a) const { SerializeFields(*this, a); }

  // Throws std::invalid_argument naming the field and value when out of range.
  void Validate() const;
  // Control steps of one trial (trial_seconds / time_step) at most.
  static constexpr double kMaxStepsPerTrial = 1e6;

 private:
  // One list for the const and the non-const visit.
  template <class Self, class Archive>
  static void SerializeFields(Self& c, Archive& a) {
    a.Visit("initial_reward", c.initial_reward, "SGA transition reward before any learning (Sec. 5); < 0");
    a.Visit("max_iterations", c.max_iterations, "budget: higher-layer iterations (Alg. 3)");
    a.Visit("max_sim_seconds", c.max_sim_seconds, "budget: s of simulated experience (Alg. 3)");
    a.Visit("failure_penalty", c.failure_penalty, "subtracted from the Eq. 8 reward when a subtask misses its subgoal");
    a.Visit("subgoal_samples", c.subgoal_samples, "Eq. 9: uniform samples of the guard");
    a.Visit("subgoal_refine_steps", c.subgoal_refine_steps, "Eq. 9: pattern-search halvings after sampling");
    a.Visit("trials", c.trials, "N: training trials per subtask (per batch with train_until_reached)");
    a.Visit("trial_seconds", c.trial_seconds, "P: length of one trial, s");
    a.Visit("time_step", c.time_step, "dt: Euler TD step and control step, s");
    a.Visit("tau", c.tau, "discount time constant, s");
    a.Visit("eta", c.eta, "learning rate: fraction of the TD error removed per step (Eq. 6 normalised by the squared gradient)");
    a.Visit("nu", c.nu, "control cost (Sec. 5)");
    a.Visit("rbf_centres", c.rbf_centres, "Gaussian centres per state dimension of the invariant box");
    a.Visit("rbf_width", c.rbf_width, "Gaussian sigma / centre spacing");
    a.Visit("rbf_cutoff", c.rbf_cutoff, "centres farther than this many sigma are skipped");
    a.Visit("rbf_normalised", c.rbf_normalised, "normalised Gaussians (the features sum to 1)");
    a.Visit("rbf_layout", c.rbf_layout, "where the Gaussian grid lies: invariant (the location's invariant box) or subtask (the box a subtask spans from its entry to its subgoal, widened by rbf_margin, on the coordinates its location moves; laid anew for each subtask, the learned V carried over)");
    a.Visit("rbf_margin", c.rbf_margin, "with rbf_layout=subtask: the box's widening on each side, in units of its span");
    a.Visit("reach_tolerance", c.reach_tolerance, "subgoal reached: max-norm distance to it at most this, state units");
    a.Visit("model_prior", c.model_prior, "V = V_model (discounted LQR value of the location's linear model) + RBF learned by TD");
    a.Visit("unremovable_weight", c.unremovable_weight, "weight of V_model's cost of error the location cannot remove");
    a.Visit("random_starts", c.random_starts, "trials after the first start from uniform states reachable from the entry");
    a.Visit("train_until_reached", c.train_until_reached, "greedy rollout after every batch of trials; stop at the first that reaches (or max_trials)");
    a.Visit("max_trials", c.max_trials, "training trials per subtask at most, with train_until_reached; >= trials");
    a.Visit("reachable_candidates", c.reachable_candidates, "Eq. 9 candidates: guard within entry + what the location can move; subgoals first set backwards");
    a.Visit("skip_unreachable", c.skip_unreachable, "a subtask whose subgoal the model puts out of reach fails without training");
    a.Visit("per_edge", c.per_edge, "V and x_s per SGA edge (predecessor, state) rather than per state");
    a.Visit("early_stopping", c.early_stopping, "a greedy rollout before training too: a value function that already reaches is not trained");
    a.Visit("model_routes", c.model_routes, "plan only SGA routes the linear model can realise (sequence LP); if there is none, the run ends at once: infeasible in the model");
    a.Visit("sequence_subgoals", c.sequence_subgoals, "the subgoals of the rest of the sequence at once, from the actual entry, by the sequence LP (centred in guards); Eq. 9's V_next ranks candidates it allows");
    a.Visit("subgoal_candidates", c.subgoal_candidates, "with sequence_subgoals: Eq. 9 candidates ranked by V_next, each checked by the LP");
    a.Visit("repeated_failures", c.repeated_failures, "the Eq. 8 failure penalty grows with an edge's consecutive failures, and a route's with its failures");
    a.Visit("moving_targets", c.moving_targets, "with model_prior: a subgoal the model cannot hold at rest (one with a velocity) is tracked along its own trajectory, and Eq. 7 adds the input that best holds it");
    a.Visit("measured_margins", c.measured_margins, "with sequence_subgoals: where a subtask is entered, each invariant slab's margin is at least twice how far the plant was measured to move what the model holds constant there (a carried object's lag)");
    a.Visit("keep_best", c.keep_best, "every greedy rollout (one before training too) validates the weights it ran with; where the last one misses and an earlier one reached, training ends with the best reaching weights");
    a.Visit("model_refit", c.model_refit, "a greedy rollout that fails refits, by least squares on its transitions, the inputs' realised gain and how what the model holds constant (a carried object's lag, a coordinate the location cannot move) moves with them; the location's input bound is cut until the refit model keeps that within half its room in the invariant or the subtask's tolerance");
    a.Visit("parallel_batches", c.parallel_batches, "every trial of a batch learns online from the weights the batch started with, on a fresh plant of its own (so trials can run in parallel, `solve --threads`); the batch ends with the weights plus every trial's change, summed in trial order");
    a.Visit("td_learning", c.td_learning, "TD trials (Alg. 2) at all; false: every subtask runs V's greedy law as it stands (with model_prior: the model alone), an ablation, not a deviation");
    a.Visit("planner", c.planner, "upper layer: value_iteration (Alg. 1), random (a random simple SGA path) or dirl (shortest path, cost -log p)");
  }
};

// One setting as plain text, for JSON, tables and `--set` (learning/ stays free of
// any serialisation library).
struct Setting {
  std::string name;
  std::string type;   // "bool", "int", "double" or "string"
  std::string value;  // bools true/false, doubles in the shortest form that reads back exactly
  std::string doc;
};

// Every setting of `config`, in Serialize order.
std::vector<Setting> Settings(const LearnerConfig& config);

// Sets one setting from text (`--set name=value`), then Validate()s. Throws
// std::invalid_argument naming the name and the value when the name is unknown (the
// message lists the known ones), the whole text does not parse as the setting's type
// (bools: true/false/1/0), or the result is out of range (Validate's message).
// `config` is unchanged when it throws. Setting `trials` above max_trials raises
// max_trials with it, as a scene file's `trials:` does.
void SetSetting(LearnerConfig& config, const std::string& name, const std::string& value);

// Switches that act only under another: `setting` does something only where `needs`
// is on too (moving_targets shapes V_model, measured_margins the sequence LP's
// margins). In the flat list of settings the pair can be written in any combination;
// ApplyDependencies makes it mean one thing.
struct SettingDependency {
  const char* setting;
  const char* needs;
};
const std::vector<SettingDependency>& SettingDependencies();

// Turns off every dependent switch whose switch it needs is off, as if it were nested
// inside it; throws SettingError (naming both settings) where such a switch is on and
// its name is in `explicitly_set` (a --set, or a key of a scene's learning: section),
// so that an invalid combination written down is refused, not silently changed.
void ApplyDependencies(LearnerConfig& config, const std::vector<std::string>& explicitly_set);

// `| setting | <preset>... | what |`, one row per setting and a column per preset in
// the given order, for docs/deviations.md.
std::string SettingsMarkdownTable(const std::vector<LearnerConfig>& presets);

// The paper's text, with each choice it leaves open fixed by a named reading
// (docs/deviations.md, "Readings of what the paper leaves open").
LearnerConfig PaperConfig();
// The paper read literally where it leaves choices open: Eq. 9 over whole guards, one
// grid of Gaussians over each location's invariant, reached within 0.01. It does not
// solve the paper's task (docs/deviations.md says why, measured).
LearnerConfig PaperLiteralConfig();
LearnerConfig DefaultConfig();

// Every scene has these presets, by name ("paper", "paper_literal", "default").
const std::vector<std::string>& PresetNames();
// Throws std::invalid_argument naming the known presets for an unknown name.
LearnerConfig PresetConfig(const std::string& name);

}  // namespace anticipate::learning
