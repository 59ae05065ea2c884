#pragma once
// The sweep model: what `anticipate bench` (and Python's anticipate.sweep) runs, as
// data. A SweepSpec names scenes (or a family's instances), backends, configurations,
// planners, settings for every run, a grid of settings, ablation modes and seeds;
// ExpandSweep turns it into groups of RunSpecs (each group one row of the tables),
// with the scaling groups after them. The same spec gives the same RunSpecs in the
// same order for any driver, so a sweep's records can be compared, sharded, resumed
// and aggregated wherever it ran.
#include <atomic>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "experiment/ablation.h"
#include "experiment/execute.h"
#include "experiment/record.h"

#include <nlohmann/json.hpp>

namespace anticipate::experiment {

using Overrides = std::vector<std::pair<std::string, std::string>>;

// A sweep option that cannot be run (an unknown mode, an empty grid, a bad shard, a
// setting a scene refuses): the CLI's exit 2, Python's ValueError.
class SweepError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct SweepSpec {
  std::vector<std::string> scenes;  // files, shipped names, chainN or family instances (FamilyInstances)
  std::vector<std::string> backends = {"bullet", "analytic"};
  std::vector<std::string> configs = {"default", "paper"};
  std::vector<std::string> planners = {"value_iteration", "random", "dirl"};
  Overrides set;                                           // every run
  std::vector<std::pair<std::string, std::string>> grid;  // NAME -> "V1,V2,...": every combination a group
  std::vector<std::string> ablation;                       // AblationMode ids; empty: no ablation
  std::string variant;                                     // a label for every group
  int seeds = 20;                                          // 1..N per group
  int threads = 1;                                         // runs at once per group
  bool quick = false;                                      // the smoke run: 2 seeds, default only, 4 iterations
  bool family = false;                                     // the scenes are one family's instances
  // Scaling groups (not with `family`): the same seeds on 1 and `threads` threads (when
  // threads > 1 and `thread_scaling`), and how time grows with RBF centres, control
  // rate and chain length (when `scaling`).
  bool thread_scaling = true;
  bool scaling = true;
  std::vector<int> rbf_centres = {5, 8, 12};
  std::vector<int> time_steps = {60, 120, 240};  // control steps per second
  std::vector<int> chains = {2, 4, 8, 16, 32};
};

// One group: a row of the tables. `alone`: a batch of its own (a timed comparison must
// not share the pool with other groups).
struct SweepGroup {
  std::string label;
  int threads = 1;
  bool alone = false;
  std::vector<RunSpec> specs;
};

// "a,b,,c" -> {"a", "b", "c"}: a comma-separated list, empty items left out (the
// CLI's lists and the grid's values).
std::vector<std::string> SplitList(const std::string& list);

// "NAME:SPLIT:0" .. "NAME:SPLIT:N-1". Throws SweepError for an unknown family or split.
std::vector<std::string> FamilyInstances(const std::string& family, const std::string& split, int instances);

// Checks the spec (ranges, modes, names; every scene x configuration x grid point's
// settings resolve) and expands it. Scenes load through `scenes` (a bad scene file
// throws its own SceneError, not a SweepError).
// `before_load` (may be empty) is called before each scene loads: a stop request can
// throw from it (a family's route checks take seconds each).
std::vector<SweepGroup> ExpandSweep(const SweepSpec& spec, SceneCache& scenes,
                                    const std::function<void()>& before_load = {});

// --grid a=1,2 --grid b=x,y: every combination, as overrides and a variant label.
std::vector<std::pair<Overrides, std::string>> GridCombinations(const std::vector<std::pair<std::string, std::string>>& grid);

// Each grid point once per mode, the mode's three switches set and its label
// "learning=ID" appended.
std::vector<std::pair<Overrides, std::string>> WithAblation(const std::vector<std::pair<Overrides, std::string>>& grid,
                                                            const std::vector<std::string>& modes);

// One run of a sweep: its scene from `scenes` (loaded and route-checked once), executed
// and tagged with the scene's family fields. `stop` as ExecuteOptions::stop.
RunRecord RunCached(SceneCache& scenes, const RunSpec& spec, const std::atomic<bool>* stop = nullptr);

// A SweepSpec from JSON (Python's anticipate.sweep): every key optional but "scenes"
// or "family" ({"name", "split", "instances"}); "set" and "grid" as objects or lists of
// [name, value] pairs (values as text, numbers or bools). Throws SweepError naming
// the key for a wrong type or an unknown key.
SweepSpec SweepSpecFromJson(const nlohmann::json& j);

// "I/N" with 0 <= I < N <= 100000.
std::pair<int, int> ParseShard(const std::string& text);
// Whether the spec at index k of a whole sweep of `size` belongs to shard I of N.
inline bool InShard(std::size_t k, int i, int n) { return static_cast<int>(k % static_cast<std::size_t>(n)) == i; }

}  // namespace anticipate::experiment
