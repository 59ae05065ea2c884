#pragma once
// A sweep is data: a RunSpec says what to run, a RunRecord what came of it. Records
// are JSON lines (one per run); executors (serial, threads, later MPI and shards)
// only decide where a spec runs, never what its record says, apart from the fields
// marked "layout" below.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace anticipate::experiment {

struct RunSpec {
  std::string scene;             // a scene file path (later also a family instance)
  std::string backend = "bullet";
  std::string config = "default";  // a named configuration of the scene
  // Learner settings applied over the named configuration, in order (`--set`, `--grid`).
  std::vector<std::pair<std::string, std::string>> overrides;
  std::uint64_t seed = 1;
  std::string variant = "-";     // a label that groups runs in the aggregate (e.g. "centres=5")
};

struct RunRecord {
  int index = -1;                // position of the spec in its sweep
  RunSpec spec;
  std::string scene_name;        // the scene's own name (tables use it)
  std::string planner;           // as resolved
  bool solved = false;
  std::string status;            // the solver's status text, or "error"
  std::string error;             // what was thrown, when status is "error"
  int iterations = 0;
  long steps = 0;                // plant (control) steps
  long physics_steps = 0;        // fixed physics steps (Bullet); = steps on the analytic plant
  long td_samples = 0;           // TD samples: control steps of learning trials
  double sim_seconds = 0;        // simulated seconds of experience
  std::string trace_hash;        // FNV-1a of the trace and the final trajectory
  std::vector<std::string> first_sequence, sequence;
  // A family instance's identity and its model check (empty family for scene files).
  std::string family, split, route_class;
  int instance = -1;
  bool feasible = true;      // in the model (scenes/feasibility.h); true for scene files
  std::string feasibility;   // the check's one-line summary
  nlohmann::json config = nlohmann::json::object();  // the fully resolved learner settings
  // Layout: these depend on the machine and the executor, not on the spec.
  double wall_seconds = 0;       // of the run itself
  double started = 0, finished = 0;  // s since the sweep started
  double peak_rss_mb = 0;        // of the process when the run finished
  int worker = 0;                // thread (within its rank) that ran it
  int rank = 0;                  // MPI rank that ran it (0 without MPI)
  std::string host;              // host name of the process that ran it

  bool failed() const { return status == "error"; }
};

nlohmann::json ToJson(const RunSpec& spec);
RunSpec RunSpecFromJson(const nlohmann::json& j);  // throws nlohmann::json::exception on a bad record
nlohmann::json ToJson(const RunRecord& record);
RunRecord RunRecordFromJson(const nlohmann::json& j);

// The record without the layout fields, as one canonical JSON text: equal for the
// same spec on the same build whatever the executor (tested).
std::string LayoutFreeText(const RunRecord& record);

// A spec's identity for --resume and for merging shards: its canonical JSON text.
// Stable across runs of the same sweep whatever the position of the spec.
std::string SpecKey(const RunSpec& spec);

// Reads a JSON-lines file of records. A torn last line (no newline, or not valid
// JSON) is skipped and counted in `torn`, when given; a bad line elsewhere throws
// std::runtime_error naming the file and the line.
// `valid_bytes`, when given, is the length of the file up to the end of its last
// whole line (where an append may continue after truncating a torn line).
// Only a regular file of at most kRecordsFileBytes is read (a folder, /dev/zero or a
// FIFO is refused by name, before any reading).
inline constexpr std::size_t kRecordsFileBytes = std::size_t{1} << 30;  // 1 GiB: ~200,000 records
std::vector<RunRecord> ReadRecords(const std::string& path, int* torn = nullptr, std::size_t* valid_bytes = nullptr);

}  // namespace anticipate::experiment
