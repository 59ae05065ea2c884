// `anticipate solve`: Alg. 3 on a scene, printed as the paper's Table 1, with
// machine-readable results under --out.
#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/commands.h"
#include "app/frames.h"
#include "app/plots.h"
#include "app/report.h"
#include "learning/run.h"
#include "scenes/scene_loader.h"
#include "sim/plants.h"

namespace po = boost::program_options;
using nlohmann::json;

namespace anticipate::app {

namespace {

json ToJson(const sim::Vector& x) {
  json a = json::array();
  for (int i = 0; i < x.size(); ++i) a.push_back(x[i]);
  return a;
}

std::string Hash(const std::string& text) {  // FNV-1a, 64 bit
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  std::ostringstream out;
  out << std::hex << std::setw(16) << std::setfill('0') << h;
  return out.str();
}

// Writes via a temporary file and rename, so a reader never sees half a file.
void WriteAtomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

std::string TraceText(const learning::SubgoalAutomaton& sga, const learning::SolveResult& r) {
  std::string text;
  for (const auto& it : r.trace) {
    json line;
    line["iteration"] = it.iteration;
    json rewards = json::object(), values = json::object(), subgoals = json::object();
    for (std::size_t e = 0; e < sga.edges.size(); ++e)
      rewards[sga.states[sga.edges[e].from].name + "->" + sga.states[sga.edges[e].to].name] = it.rewards[e];
    for (std::size_t s = 0; s < sga.states.size(); ++s)
      values[sga.states[s].name] = std::isinf(it.values[s]) ? json(nullptr) : json(it.values[s]);
    for (const auto& [s, x] : it.subgoals) subgoals[sga.states[s].name] = ToJson(x);
    line["rewards"] = rewards;
    line["values"] = values;
    json seq = json::array();
    for (int s : it.sequence) seq.push_back(sga.states[s].name);
    line["sequence"] = seq;
    line["subgoals"] = subgoals;
    json subtasks = json::array();
    for (const auto& sub : it.subtasks) {
      const auto& e = sga.edges[sub.edge];
      subtasks.push_back({{"edge", sga.states[e.from].name + "->" + sga.states[e.to].name},
                          {"outcome", learning::ToString(sub.outcome)},
                          {"trials", sub.trials},
                          {"steps", sub.steps},
                          {"sim_seconds", sub.seconds},
                          {"entry", ToJson(sub.entry)},
                          {"target", sub.target.size() ? ToJson(sub.target) : json(nullptr)},
                          {"end", ToJson(sub.end)}});
    }
    line["subtasks"] = subtasks;
    text += line.dump() + "\n";
  }
  return text;
}

std::string TrajectoryText(const sim::HybridAutomaton& ha, const learning::SolveResult& r) {
  std::ostringstream out;
  out << std::setprecision(17) << "t,location";
  for (const auto& v : ha.variables) out << "," << v.name;
  for (const auto& u : ha.inputs) out << "," << u.name;
  out << "\n";
  for (const auto& p : r.trajectory) {
    out << p.t << "," << ha.locations[p.location].name;
    for (int i = 0; i < p.x.size(); ++i) out << "," << p.x[i];
    for (int i = 0; i < p.u.size(); ++i) out << "," << p.u[i];
    out << "\n";
  }
  return out.str();
}

}  // namespace

int RunSolve(const std::vector<std::string>& args) {
  po::options_description options("options");
  options.add_options()("backend", po::value<std::string>()->default_value("bullet"), "plant: bullet | analytic")(
      "seed", po::value<long long>()->default_value(1), "random seed (>= 0) of the run")(
      "config", po::value<std::string>()->default_value("default"), "learner configuration: paper | default")(
      "planner", po::value<std::string>(), "upper layer: value_iteration (the paper's) | random | dirl")(
      "out", po::value<std::string>(), "write summary.json, trace.jsonl and trajectory.csv into this folder")(
      "quiet,q", "print only the summary line")(
      "frames", "with --out: render the final execution to DIR/frames/000000.png ...")(
      "frames-all", "with --out: also every trial of every iteration, DIR/frames_all/<iteration>_<from>-<to>_<trial>/")(
      "fps", po::value<double>()->default_value(30), "frames per second of simulated time")(
      "size", po::value<std::string>()->default_value("640x480"), "frame size WIDTHxHEIGHT")(
      "video", "with --frames: also DIR/video.mp4 (needs ffmpeg)")(
      "plots", "with --out: the paper's Fig. 6 for this run in DIR/plots/ (needs gnuplot for the PNGs)");
  po::variables_map vm;
  if (!ParseScene("solve", "Runs the hierarchical learner (Alg. 3) on a scene.", args, options, vm)) return 0;
  const long long seed = vm["seed"].as<long long>();
  if (seed < 0) throw po::error("--seed must be >= 0, got " + std::to_string(seed));
  const std::string backend = vm["backend"].as<std::string>();
  if (std::ranges::find(sim::PlantNames(), backend) == sim::PlantNames().end())
    throw po::error("unknown --backend '" + backend + "' (available: " + sim::PlantNameList() + ")");
  const auto loaded = scenes::LoadScene(vm["scene"].as<std::string>());
  const scenes::Scene& scene = *loaded;
  learning::LearnerConfig config = scene.Config(vm["config"].as<std::string>());
  if (vm.count("planner")) {
    config.planner = vm["planner"].as<std::string>();
    try {
      config.Validate();
    } catch (const std::invalid_argument& e) {
      throw po::error(std::string("--planner: ") + e.what());
    }
  }
  const bool quiet = vm.count("quiet") > 0;
  const FrameOptions frame_options = ParseFrameOptions(vm);
  if ((vm.count("frames") || vm.count("frames-all") || vm.count("video") || vm.count("plots")) && !vm.count("out"))
    throw po::error("--frames, --frames-all, --video and --plots need --out DIR");
  if (vm.count("frames-all") && !scene.world.present) throw po::error("--frames-all needs a scene with a world: section");
  if (vm.count("frames") && !scene.world.present)
    throw po::error("--frames needs a scene with a world: section");
  std::filesystem::path out_dir;
  if (vm.count("out")) {
    out_dir = vm["out"].as<std::string>();
    std::filesystem::create_directories(out_dir);
  }

  const auto& ha = scene.automaton;
  const auto automaton = std::make_shared<const sim::HybridAutomaton>(ha);
  const auto sga_owner = std::make_shared<const learning::SubgoalAutomaton>(learning::BuildSubgoalAutomaton(ha));
  const auto& sga = *sga_owner;
  // A fresh world per run.
  learning::Run learner(automaton, sga_owner, config, static_cast<std::uint64_t>(seed),
                        sim::MakePlant(backend, *automaton, scene.world));
  sim::Plant& plant = learner.plant();
  int trials_rendered = 0;
  if (vm.count("frames-all")) {
    std::filesystem::remove_all(out_dir / "frames_all");
    learner.SetTrialCallback([&](int iteration, int edge, int trial, const std::vector<sim::TrajectoryPoint>& points) {
      if (points.empty()) return;
      std::ostringstream name;
      name << std::setfill('0') << std::setw(3) << iteration << "_" << sga.states[sga.edges[edge].from].name << "-"
           << sga.states[sga.edges[edge].to].name << "_" << std::setw(4) << trial;
      RenderTrajectory(scene, points, (out_dir / "frames_all" / name.str()).string(), frame_options);
      ++trials_rendered;
    });
  }
  const bool tty = isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  const auto result = learner.Solve([&](const learning::IterationRecord& it) {
    if (!quiet) {
      std::cout << "iteration " << it.iteration << ": sequence " << SequenceText(sga, it.sequence) << "\n";
      PrintValueTable(std::cout, sga, {it.values}, {it.sequence}, {"W^" + std::to_string(it.iteration - 1)});
      for (const auto& sub : it.subtasks)
        std::cout << "  " << sga.states[sga.edges[sub.edge].from].name << " -> " << sga.states[sga.edges[sub.edge].to].name
                  << ": " << learning::ToString(sub.outcome) << " (" << sub.trials << " trials, " << sub.steps << " steps), target "
                  << (sub.target.size() ? VectorText(sub.target) : "-") << ", end " << VectorText(sub.end) << "\n";
    } else if (tty) {
      std::cerr << "\riteration " << it.iteration << "/" << config.max_iterations << std::flush;
    }
  });
  if (quiet && tty) std::cerr << "\r" << std::string(30, ' ') << "\r";
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const std::string trace = TraceText(sga, result);
  const std::string trajectory = TrajectoryText(ha, result);
  const std::string hash = Hash(trace + trajectory);
  std::cout << std::setprecision(4) << (result.solved ? "SOLVED" : "NOT SOLVED") << ": " << ToString(result.status)
            << "; seed " << seed << ", config " << config.name << ", backend " << backend << ", "
            << result.iterations << " iterations, sequence " << SequenceText(sga, result.sequence)
            << ", final state " << VectorText(result.final_state) << " (error " << result.final_error << "), "
            << result.sim_steps << " steps, " << result.sim_seconds << " s simulated, " << wall << " s wall, "
            << std::fixed << std::setprecision(0) << (wall > 0 ? result.sim_steps / wall : 0.0)
            << " steps/s, trace " << hash << "\n";

  if (!out_dir.empty()) {
    json summary;
    summary["scene"] = scene.path;
    summary["solved"] = result.solved;
    summary["status"] = ToString(result.status);
    summary["seed"] = seed;
    summary["config"] = config.name;
    summary["backend"] = backend;
    summary["iterations"] = result.iterations;
    json first = json::array(), seq = json::array(), subgoals = json::object();
    for (int s : result.first_sequence) first.push_back(sga.states[s].name);
    for (int s : result.sequence) seq.push_back(sga.states[s].name);
    for (const auto& [s, x] : result.subgoals) subgoals[sga.states[s].name] = ToJson(x);
    summary["first_sequence"] = first;
    summary["sequence"] = seq;
    summary["subgoals"] = subgoals;
    summary["final_location"] = result.final_location >= 0 ? ha.locations[result.final_location].name : "";
    summary["final_state"] = ToJson(result.final_state);
    summary["final_error"] = result.final_error;
    summary["sim_steps"] = result.sim_steps;
    summary["sim_seconds"] = result.sim_seconds;
    summary["wall_seconds"] = wall;
    summary["steps_per_second"] = wall > 0 ? result.sim_steps / wall : 0.0;
    summary["trace_hash"] = hash;
    if (const sim::PhysicsWorld* physics = plant.Physics()) {
      summary["physics_steps"] = physics->PhysicsSteps();
      json bodies = json::object();
      const auto poses = physics->Poses();
      for (std::size_t b = 0; b < poses.size(); ++b) {
        const auto& p = poses[b];
        bodies[scene.world.bodies[b].name] = {{"position", {p.position.x(), p.position.y(), p.position.z()}},
                                               {"orientation", {p.orientation.w(), p.orientation.x(), p.orientation.y(), p.orientation.z()}},
                                               {"held", physics->Holding(static_cast<int>(b))}};
      }
      summary["bodies"] = bodies;
    }
    WriteAtomically(out_dir / "trace.jsonl", trace);
    WriteAtomically(out_dir / "trajectory.csv", trajectory);
    WriteAtomically(out_dir / "summary.json", summary.dump(2) + "\n");
    if (vm.count("frames") || vm.count("frames-all") || vm.count("video"))
      WriteFrames(scene, result.trajectory, out_dir, frame_options);
    if (vm.count("frames-all"))
      std::cout << "frames-all: " << trials_rendered << " trials in " << (out_dir / "frames_all").string() << "\n";
    if (vm.count("plots")) std::cout << WritePlots(scene, sga, learner, result, (out_dir / "plots").string()) << "\n";
  }
  return result.solved ? 0 : 3;
}

}  // namespace anticipate::app
