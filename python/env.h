#pragma once
// The C++ core of the Python environments (python/anticipate/env.py wraps it): one
// plant stepped by the caller's actions, with the paper's reward and Gymnasium's
// episode rules. Plain C++ (no Python types) so the binding stays a thin layer.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/renderer.h"
#include "scenes/scene.h"
#include "sim/kinematic_tree.h"
#include "sim/plant.h"

namespace anticipate::python {

using sim::Vector;

struct EnvOptions {
  std::string backend = "bullet";
  std::string config = "default";  // the scene configuration giving nu, time_step, trial_seconds
  // Subtask variant: run only in `location` and end when the guard of `transition`
  // (an automaton transition out of it; -1: its first) is reached. -1: the whole task.
  int location = -1;
  int transition = -1;
  std::optional<Vector> target;      // x_s of the reward; default: see docs/python.md
  double time_step = 0;              // s per step; 0: the configuration's time_step
  double time_limit = 0;             // s per episode, then truncated; 0: see docs/python.md
  std::optional<bool> random_start;  // default: false for the task, true for a subtask
  std::uint64_t seed = 0;            // the stream until the first reset(seed)
  int width = 640, height = 480;     // render() size, pixels
  // When the state counts as having left the invariant (one episode definition on both
  // backends, docs/python.md): "model" (default): the observed state is outside, or the
  // location's flow (sim::Rk4Step) from the step's observed start state under the
  // step's input leaves it (a joint limit or contact held the arm inside; on the
  // analytic backend this is the plant's own step, so nothing changes there);
  // "observed": only the observed state (Bullet's joint limits then keep arms in).
  std::string invariant_exit = "model";
};

struct StepResult {
  Vector x;
  int location = -1;
  double reward = 0;
  bool terminated = false, truncated = false;
  bool success = false;         // the final set (task) or the guard (subtask) was reached
  bool left_invariant = false;  // the state left the location's invariant: terminated
  bool held = false;            // left_invariant by the model's step only (the plant held the observed state inside)
  int transition = -1;          // the automaton transition taken at this step, -1 none
};

class Env {
 public:
  // Keeps `scene` alive. Throws std::invalid_argument naming a bad option or value.
  Env(std::shared_ptr<const scenes::Scene> scene, const EnvOptions& options);

  // Starts an episode. `seed` reseeds the start stream (learning::MakeStream(seed,
  // kTrialStarts)); without one the stream goes on. `location`/`state` override the
  // start (a state must have the state dimension, be finite and lie in the location's
  // invariant: std::invalid_argument naming the coordinate, its value and the bounds).
  void Reset(std::optional<std::uint64_t> seed, std::optional<int> location, std::optional<Vector> state);
  // `action`: the inputs (input units), then for the task one more component choosing
  // a transition (0 stay, k: automaton transition k - 1). Throws std::invalid_argument
  // for a wrong length or a non-finite value, std::logic_error after the episode ended
  // or before the first Reset.
  StepResult Step(const Vector& action);

  // Top-down RGB, height x width x 3. Throws std::runtime_error without a world.
  render::Image Render();

  Vector State() const { return plant_->State(); }
  int Location() const { return plant_->Location(); }
  const scenes::Scene& scene() const { return *scene_; }
  std::shared_ptr<const scenes::Scene> scene_ptr() const { return scene_; }
  const EnvOptions& options() const { return options_; }
  int ActionDimension() const;
  Vector ActionLow() const;
  Vector ActionHigh() const;
  // Bounds of the continuous state: the union of the invariants (task) or the one invariant (subtask).
  Vector StateLow() const { return state_lo_; }
  Vector StateHigh() const { return state_hi_; }
  const Vector& target() const { return target_; }
  double time_step() const { return dt_; }
  double time_limit() const { return time_limit_; }
  long episode_steps() const { return steps_; }
  long plant_steps() const { return plant_->Steps(); }  // in this episode
  bool subtask() const { return options_.location >= 0; }
  int transition() const { return transition_; }

 private:
  bool Reached(int location, const Vector& x) const;

  std::shared_ptr<const scenes::Scene> scene_;
  EnvOptions options_;
  std::unique_ptr<sim::Plant> plant_;
  Vector limits_, target_, state_lo_, state_hi_;
  double nu_ = 0, dt_ = 0, time_limit_ = 0;
  bool distance_reward_ = false;  // config td.reward = distance
  long max_steps_ = 0, steps_ = 0;
  int transition_ = -1;  // subtask: the guard to reach
  bool random_start_ = false;
  bool model_exit_ = true;
  bool started_ = false, ended_ = false;
  sim::Rng rng_;
  std::unique_ptr<sim::KinematicTree> tree_;    // for render() without a physics world
  std::unique_ptr<render::Renderer> renderer_;  // made at the first render()
};

// Steps/s of bare Plant::Step calls on this scene's plant (zero input, restarting at
// the initial state when it leaves the invariant): the C++ side of the binding
// overhead figure (bench/python_throughput.py).
double PlantStepRate(const scenes::Scene& scene, const std::string& backend, double time_step, long steps);

}  // namespace anticipate::python
