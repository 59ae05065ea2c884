#pragma once
// One run from a RunSpec: the scene (shared, read-only), the resolved learner
// configuration, a fresh plant from the registry, a learning::Run, and what comes
// out of it as text and as a record. `solve` and every sweep (bench, later MPI and
// Python) go through Execute, so a run's trace hash is the same whichever started it.
#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>

#include "experiment/record.h"
#include "learning/run.h"
#include "scenes/scene.h"

namespace anticipate::experiment {

// The named configuration of the scene with the spec's overrides applied in order.
// Throws std::invalid_argument naming the setting and the value.
learning::LearnerConfig ResolveConfig(const scenes::Scene& scene, const RunSpec& spec);

// The resolved settings as a JSON object (typed: bools, numbers, strings).
nlohmann::json SettingsJson(const learning::LearnerConfig& config);

struct ExecuteOptions {
  std::function<void(const learning::IterationRecord&)> on_iteration;
  learning::Run::TrialCallback on_trial;
  // The scene's route check, when the sweep has it (SceneEntry::routes): runs share it.
  std::shared_ptr<const learning::FeasibilityReport> routes;
  // Learning trials of a batch run at once (config.trainer.batches = parallel; Run::SetTrialThreads).
  int trial_threads = 1;
  // Not owned: once true, Execute throws sim::Stopped within one control step
  // (Run::SetStopFlag). Neither this nor on_progress changes the run's result.
  const std::atomic<bool>* stop = nullptr;
  learning::Run::ProgressCallback on_progress;
};

struct RunOutput {
  std::shared_ptr<const scenes::Scene> scene;
  learning::LearnerConfig config;       // resolved
  std::unique_ptr<learning::Run> run;   // owns the plant; for plots and the final poses
  std::string trace_text;               // trace.jsonl: a header line, then one line per iteration
  std::string trajectory_text;          // trajectory.csv of the final execution
  std::string trace_hash;               // FNV-1a of the iteration lines and the trajectory
  RunRecord record;                     // index and layout fields are the executor's to fill
  const learning::SolveResult& result() const { return run->Result(); }
};

// Throws what the scene, the configuration or the plant throw (std::invalid_argument,
// std::runtime_error); executors turn that into an error record.
RunOutput Execute(std::shared_ptr<const scenes::Scene> scene, const RunSpec& spec, const ExecuteOptions& options = {});

// summary.json of a run, as `solve --out` writes it.
nlohmann::json SummaryJson(const RunOutput& output, double wall_seconds);

// FNV-1a (64 bit) as 16 hex digits.
std::string Hash(const std::string& text);

// A scene by reference with what a sweep records about it.
struct SceneEntry {
  std::shared_ptr<const scenes::Scene> scene;
  std::string family, split, route_class;  // family instances only
  int instance = -1;
  bool feasible = true;
  std::string feasibility;
  std::shared_ptr<const learning::FeasibilityReport> routes;  // checked once, for the default's trial_seconds
};

// Loads a scene file or generates a family instance (then also checks its
// feasibility in the model, with the scene's default configuration). `stop`: as
// ExecuteOptions::stop, for the route check (sim::Stopped).
SceneEntry LoadEntry(const std::string& ref, const std::atomic<bool>* stop = nullptr);

// Copies an entry's family fields into a record.
void Tag(RunRecord& record, const SceneEntry& entry);

// Scenes by reference, each loaded (and checked) once and shared by the runs of a
// sweep. Thread-safe.
class SceneCache {
 public:
  const SceneEntry& Get(const std::string& ref);
  // Passed to LoadEntry (not owned).
  void SetStopFlag(const std::atomic<bool>* stop) { stop_ = stop; }

 private:
  const std::atomic<bool>* stop_ = nullptr;
  std::mutex mutex_;
  std::map<std::string, std::unique_ptr<SceneEntry>> entries_;
};

}  // namespace anticipate::experiment
