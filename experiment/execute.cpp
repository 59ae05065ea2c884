#include <algorithm>
#include "experiment/execute.h"

#include <charconv>
#include <cstring>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "scenes/families.h"
#include "scenes/feasibility.h"
#include "scenes/scene_ref.h"
#include "scenes/validate.h"
#include "sim/plants.h"

using nlohmann::json;

namespace anticipate::experiment {

namespace {

json ToJson(const sim::Vector& x) {
  json a = json::array();
  for (int i = 0; i < x.size(); ++i) a.push_back(x[i]);
  return a;
}

std::string EdgeName(const learning::SubgoalAutomaton& sga, int edge) {
  const auto& e = sga.edges[edge];
  return sga.states[e.from].name + "->" + sga.states[e.to].name;
}

std::vector<std::string> Names(const learning::SubgoalAutomaton& sga, const std::vector<int>& sequence) {
  std::vector<std::string> out;
  for (int s : sequence) out.push_back(sga.states[s].name);
  return out;
}

// One line per iteration; each subtask carries its learning curve.
std::string IterationLines(const learning::SubgoalAutomaton& sga, const learning::SolveResult& r) {
  std::string text;
  for (const auto& it : r.trace) {
    json line;
    line["iteration"] = it.iteration;
    json rewards = json::object(), values = json::object(), subgoals = json::object();
    for (std::size_t e = 0; e < sga.edges.size(); ++e) rewards[EdgeName(sga, static_cast<int>(e))] = it.rewards[e];
    for (std::size_t s = 0; s < sga.states.size(); ++s)
      values[sga.states[s].name] = std::isinf(it.values[s]) ? json(nullptr) : json(it.values[s]);
    for (const auto& [s, x] : it.subgoals) subgoals[sga.states[s].name] = ToJson(x);
    line["rewards"] = rewards;
    line["values"] = values;
    line["sequence"] = Names(sga, it.sequence);
    line["subgoals"] = subgoals;
    json subtasks = json::array();
    for (const auto& sub : it.subtasks) {
      subtasks.push_back({{"edge", EdgeName(sga, sub.edge)},
                          {"outcome", learning::ToString(sub.outcome)},
                          {"trials", sub.trials},
                          {"steps", sub.steps},
                          {"sim_seconds", sub.seconds},
                          {"entry", ToJson(sub.entry)},
                          {"target", sub.target.size() ? ToJson(sub.target) : json(nullptr)},
                          {"end", ToJson(sub.end)}});
      json curve = json::array();
      for (const auto& p : sub.curve)
        curve.push_back({{"trials", p.trials},
                         {"samples", p.samples},
                         {"reached", p.reached},
                         {"distance", std::isfinite(p.distance) ? json(p.distance) : json(nullptr)},
                         {"mean_abs_td", p.mean_abs_td}});
      subtasks.back()["samples"] = sub.samples;
      subtasks.back()["restored"] = sub.restored;
      subtasks.back()["input_scale"] = sub.input_scale;
      subtasks.back()["refits"] = sub.refits;
      subtasks.back()["held_drift"] = sub.held_drift;
      subtasks.back()["curve"] = curve;
    }
    line["subtasks"] = subtasks;
    text += line.dump() + "\n";
  }
  return text;
}

// printf's %.17g (what std::ostream gives with setprecision(17)), without a stream,
// and a column's text reused while its value stays (a coordinate the location holds,
// an idle input): formatting a long trajectory took as long as a tenth of its solve.
class NumberColumns {
 public:
  void Append(std::string& out, std::size_t column, double value) {
    if (column >= last_.size()) last_.resize(column + 1);
    Last& last = last_[column];
    if (last.text.empty() || std::memcmp(&last.value, &value, sizeof value) != 0) {
      char buffer[32];
      const auto end = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 17).ptr;
      last.text.assign(buffer, end);
      last.value = value;
    }
    out += last.text;
  }

 private:
  struct Last {
    double value = 0;
    std::string text;
  };
  std::vector<Last> last_;
};

std::string TrajectoryText(const sim::HybridAutomaton& ha, const learning::SolveResult& r) {
  std::string out = "t,location";
  for (const auto& v : ha.variables) out += "," + v.name;
  for (const auto& u : ha.inputs) out += "," + u.name;
  out += "\n";
  NumberColumns numbers;  // column 0 the time, then the state's, then the input's
  out.reserve(out.size() + r.trajectory.size() * (1 + ha.variables.size() + ha.inputs.size()) * 20);
  for (const auto& p : r.trajectory) {
    numbers.Append(out, 0, p.t);
    out += ",";
    out += ha.locations[p.location].name;
    for (int i = 0; i < p.x.size(); ++i) {
      out += ",";
      numbers.Append(out, 1 + i, p.x[i]);
    }
    for (int i = 0; i < p.u.size(); ++i) {
      out += ",";
      numbers.Append(out, 1 + p.x.size() + i, p.u[i]);
    }
    out += "\n";
  }
  return out;
}

}  // namespace

std::string Hash(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  std::ostringstream out;
  out << std::hex << std::setw(16) << std::setfill('0') << h;
  return out.str();
}

learning::LearnerConfig ResolveConfig(const scenes::Scene& scene, const RunSpec& spec) {
  learning::LearnerConfig config = scene.Config(spec.config);
  std::vector<std::string> named;
  for (const auto& [name, value] : spec.overrides) named.push_back(name);
  learning::SetSettings(config, spec.overrides);
  learning::ApplyDependencies(config, named);
  // `--set td.time_step=...` may ask more physics steps per control step than a run can
  // take; a scene's own settings were checked by Validate.
  const std::string budget = scenes::PhysicsBudgetIssue(scene.spec.world, config);
  if (!budget.empty()) throw std::invalid_argument("learner setting 'td.time_step': " + budget);
  return config;
}

json SettingsJson(const learning::LearnerConfig& config) {
  json j = json::object();
  for (const auto& s : learning::Settings(config)) {
    json::json_pointer at("/" + [&] {
      std::string p = s.name;
      std::replace(p.begin(), p.end(), '.', '/');
      return p;
    }());
    if (s.type == "bool") j[at] = s.value == "true";
    else if (s.type == "int") j[at] = std::stoll(s.value);
    else if (s.type == "double") j[at] = std::stod(s.value);
    else j[at] = s.value;
  }
  return j;
}

RunOutput Execute(std::shared_ptr<const scenes::Scene> scene, const RunSpec& spec, const ExecuteOptions& options) {
  RunOutput out;
  out.scene = scene;
  out.config = ResolveConfig(*scene, spec);
  // Aliasing pointers: the run keeps the whole scene alive through its automaton.
  const std::shared_ptr<const sim::HybridAutomaton> automaton(scene, &scene->automaton);
  const std::shared_ptr<const learning::SubgoalAutomaton> sga(scene, &scene->sga);
  // The route check (model_routes) here rather than in Run's constructor, where it
  // would be: the same report, but its LPs (seconds on a 6-D task) see the stop flag.
  std::shared_ptr<const learning::FeasibilityReport> routes = options.routes;
  if ((out.config.upper.routes == "model_feasible") && (!routes || routes->horizon != out.config.trainer.trial_seconds)) {
    learning::SequenceLpOptions lp;
    lp.horizon = out.config.trainer.trial_seconds;
    lp.stop = options.stop;
    routes = std::make_shared<const learning::FeasibilityReport>(learning::CheckRoutes(scene->automaton, scene->sga, lp));
  }
  out.run = std::make_unique<learning::Run>(automaton, sga, out.config, spec.seed,
                                            sim::MakePlant(spec.backend, scene->automaton, scene->world), routes);
  if (options.on_trial) out.run->SetTrialCallback(options.on_trial);
  out.run->SetTrialThreads(options.trial_threads);
  out.run->SetStopFlag(options.stop);
  if (options.on_progress) out.run->SetProgressCallback(options.on_progress);
  const auto start = std::chrono::steady_clock::now();
  const learning::SolveResult& result = out.run->Solve(options.on_iteration);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const std::string lines = IterationLines(scene->sga, result);
  out.trajectory_text = TrajectoryText(scene->automaton, result);
  out.trace_hash = Hash(lines + out.trajectory_text);
  const json settings = SettingsJson(out.config);
  const json header = {{"run", {{"scene", spec.scene},
                                {"scene_name", scene->name},
                                {"backend", spec.backend},
                                {"config", spec.config},
                                {"seed", spec.seed},
                                {"settings", settings}}}};
  out.trace_text = header.dump() + "\n" + lines;

  RunRecord& r = out.record;
  r.spec = spec;
  r.scene_name = scene->name;
  r.planner = out.config.upper.planner;
  r.solved = result.solved;
  r.status = learning::ToString(result.status);
  r.iterations = result.iterations;
  r.steps = result.sim_steps;
  const sim::PhysicsWorld* physics = out.run->plant().Physics();
  r.physics_steps = physics ? physics->PhysicsSteps() + out.run->OtherPhysicsSteps() : result.sim_steps;
  r.sim_seconds = result.sim_seconds;
  r.td_samples = result.td_samples;
  r.trace_hash = out.trace_hash;
  r.first_sequence = Names(scene->sga, result.first_sequence);
  r.sequence = Names(scene->sga, result.sequence);
  r.config = settings;
  r.wall_seconds = wall;
  return out;
}

json SummaryJson(const RunOutput& o, double wall) {
  const auto& r = o.result();
  const auto& sga = o.scene->sga;
  const auto& ha = o.scene->automaton;
  json summary;
  summary["scene"] = o.record.spec.scene;
  // A scene file also by its absolute path, so that `render DIR` finds it from any
  // folder (the reference as given may be relative). Family instances and chainN
  // are no files.
  std::error_code error;
  if (!scenes::IsFamilyRef(o.record.spec.scene) && std::filesystem::is_regular_file(o.record.spec.scene, error))
    summary["scene_file"] = std::filesystem::absolute(o.record.spec.scene, error).lexically_normal().string();
  summary["scene_name"] = o.scene->name;
  summary["solved"] = r.solved;
  summary["status"] = learning::ToString(r.status);
  if (!r.infeasible_reason.empty()) summary["infeasible_reason"] = r.infeasible_reason;
  summary["seed"] = o.record.spec.seed;
  summary["config"] = o.record.spec.config;
  summary["settings"] = SettingsJson(o.config);
  summary["backend"] = o.record.spec.backend;
  summary["iterations"] = r.iterations;
  json subgoals = json::object();
  for (const auto& [s, x] : r.subgoals) subgoals[sga.states[s].name] = ToJson(x);
  summary["first_sequence"] = Names(sga, r.first_sequence);
  summary["sequence"] = Names(sga, r.sequence);
  summary["subgoals"] = subgoals;
  summary["final_location"] = r.final_location >= 0 ? ha.locations[r.final_location].name : "";
  summary["final_state"] = ToJson(r.final_state);
  summary["final_error"] = r.final_error;
  summary["sim_steps"] = r.sim_steps;
  summary["sim_seconds"] = r.sim_seconds;
  // sim_steps and sim_seconds by kind (learning::SolveResult): they add up to the totals.
  summary["steps_by_kind"] = {{"learning", r.td_samples},
                              {"validation", r.validation_steps},
                              {"execution", r.execution_steps},
                              {"last_execution", r.last_execution_steps}};
  summary["sim_seconds_by_kind"] = {{"learning", r.td_seconds},
                                    {"validation", r.validation_seconds},
                                    {"execution", r.execution_seconds},
                                    {"last_execution", r.last_execution_seconds}};
  summary["td_samples"] = r.td_samples;
  summary["trajectory_rows"] = r.trajectory.size();
  summary["wall_seconds"] = wall;
  summary["steps_per_second"] = wall > 0 ? r.sim_steps / wall : 0.0;
  summary["trace_hash"] = o.trace_hash;
  if (const sim::PhysicsWorld* physics = o.run->plant().Physics()) {
    summary["physics_steps"] = physics->PhysicsSteps() + o.run->OtherPhysicsSteps();
    json bodies = json::object();
    const auto poses = physics->Poses();
    for (std::size_t b = 0; b < poses.size(); ++b) {
      const auto& p = poses[b];
      bodies[o.scene->world.bodies[b].name] = {
          {"position", {p.position.x(), p.position.y(), p.position.z()}},
          {"orientation", {p.orientation.w(), p.orientation.x(), p.orientation.y(), p.orientation.z()}},
          {"held", physics->Holding(static_cast<int>(b))}};
    }
    summary["bodies"] = bodies;
  }
  return summary;
}

SceneEntry LoadEntry(const std::string& ref, const std::atomic<bool>* stop) {
  SceneEntry entry;
  if (scenes::IsFamilyRef(ref)) {
    const scenes::FamilyInstance instance = scenes::Generate(scenes::ParseFamilyRef(ref));
    entry.scene = scenes::Compile(instance.spec, ref);
    entry.family = instance.family;
    entry.split = scenes::ToString(instance.split);
    entry.route_class = instance.route_class;
    entry.instance = instance.index;
    const scenes::ModelFeasibility check = scenes::CheckFeasibility(*entry.scene, entry.scene->Config("default"), stop);
    entry.feasible = check.feasible;
    entry.feasibility = check.summary;
    entry.routes = check.report;
  } else {
    entry.scene = scenes::LoadSceneRef(ref);
    entry.routes = scenes::CheckFeasibility(*entry.scene, entry.scene->Config("default"), stop).report;
  }
  return entry;
}

void Tag(RunRecord& r, const SceneEntry& e) {
  r.family = e.family;
  r.split = e.split;
  r.route_class = e.route_class;
  r.instance = e.instance;
  r.feasible = e.feasible;
  r.feasibility = e.feasibility;
}

const SceneEntry& SceneCache::Get(const std::string& ref) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = entries_.find(ref);
    if (it != entries_.end()) return *it->second;
  }
  auto entry = std::make_unique<SceneEntry>(LoadEntry(ref, stop_));  // outside the lock: loads run in parallel
  std::lock_guard<std::mutex> lock(mutex_);
  return *entries_.emplace(ref, std::move(entry)).first->second;
}

}  // namespace anticipate::experiment
