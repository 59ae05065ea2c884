// `anticipate solve`: Alg. 3 on a scene (or a family instance), printed as the
// paper's Table 1, with machine-readable results under --out. The run itself is
// experiment::Execute, the same core every sweep uses.
#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>

#include "app/commands.h"
#include "app/frames.h"
#include "app/plots.h"
#include "app/progress.h"
#include "app/report.h"
#include "app/run_folder.h"
#include "app/stop.h"
#include "experiment/atomic_file.h"
#include "experiment/execute.h"
#include "scenes/scene_ref.h"
#include "sim/names.h"
#include "sim/plants.h"

namespace po = boost::program_options;
using nlohmann::json;

namespace anticipate::app {
namespace {

// A subtask's steps by kind (the accounting of learning::SolveResult): "412 TD samples,
// 84 validation, 250 executed steps", the samples as the plot titles count them.
std::string StepsText(const learning::SubtaskRecord& sub) {
  std::ostringstream out;
  out << sub.samples << " TD samples, " << sub.steps - sub.samples - sub.execution_steps << " validation, "
      << sub.execution_steps << " executed steps";
  return out.str();
}

std::string FormatScale(double scale) {
  std::ostringstream out;
  out << std::setprecision(3) << scale;
  return out.str();
}

}  // namespace

int RunSolve(const std::vector<std::string>& args) {
  InstallStopHandlers();
  po::options_description options("options");
  std::string config_help = "learner configuration:";
  for (const std::string& name : learning::PresetNames())
    config_help += (name == learning::PresetNames().front() ? " " : " | ") + name;
  options.add_options()("backend", po::value<std::string>()->default_value("bullet"),
                        ("plant: " + sim::PlantNameList()).c_str())(
      "seed", po::value<long long>()->default_value(1), "random seed (>= 0) of the run")(
      "config", po::value<std::string>()->default_value("default"), config_help.c_str())(
      "planner", po::value<std::string>(), "upper layer: value_iteration (the paper's) | random | dirl")(
      "set", po::value<std::vector<std::string>>()->composing(),
      "learner setting NAME=VALUE over the configuration (repeatable, each NAME once; `anticipate settings` lists them)")(
      "out", po::value<std::string>(), "write summary.json, trace.jsonl and trajectory.csv into this folder")(
      "quiet,q", "print only the summary line (and no progress line on stderr)")(
      "frames", "with --out: render the final execution to DIR/frames/000000.png ...")(
      "frames-all", "with --out: also every trial of every iteration, DIR/frames_all/<iteration>_<from>-<to>_<trial>/")(
      "fps", po::value<double>()->default_value(30), "frames per second of simulated time")(
      "size", po::value<std::string>()->default_value("640x480"), "frame size WIDTHxHEIGHT")(
      "video", "with --frames: also DIR/video.mp4 (needs ffmpeg)")(
      "plots", "with --out: the paper's Fig. 6 for this run and the learning curves of the subtasks that trained "
      "(learning_<iteration>_<from>_<to>.png) in DIR/plots/ (needs gnuplot for the PNGs)")(
      "threads", po::value<int>()->default_value(1),
      "learning trials of a batch run at once with parallel_batches=true (same result for any number)");
  po::variables_map vm;
  if (!ParseScene("solve", "Runs the hierarchical learner (Alg. 3) on a scene: a file, a shipped scene (paper_arm2dof), a family "
                  "instance (NAME:SPLIT:K) or chainN (no world: the analytic backend unless --backend says otherwise).",
                  args, options, vm))
    return 0;
  experiment::RunSpec spec;
  spec.scene = vm["scene"].as<std::string>();
  const long long seed = vm["seed"].as<long long>();
  if (seed < 0) throw po::error("--seed must be >= 0, got " + std::to_string(seed));
  spec.seed = static_cast<std::uint64_t>(seed);
  spec.backend = vm["backend"].as<std::string>();
  if (std::ranges::find(sim::PlantNames(), spec.backend) == sim::PlantNames().end())
    throw po::error("unknown --backend '" + spec.backend + "'" + sim::DidYouMean(spec.backend, sim::PlantNames()) +
                    " (available: " + sim::PlantNameList() + ")");
  spec.config = vm["config"].as<std::string>();
  spec.overrides = ParseSettingList(vm, "set");
  if (vm.count("planner")) spec.overrides.emplace_back("planner", vm["planner"].as<std::string>());
  const int threads = vm["threads"].as<int>();
  if (threads < 1 || threads > 256) throw po::error("--threads must be in 1..256, got " + std::to_string(threads));
  const bool quiet = vm.count("quiet") > 0;
  FrameOptions frame_options = ParseFrameOptions(vm);
  frame_options.progress = !quiet;
  if ((vm.count("frames") || vm.count("frames-all") || vm.count("video") || vm.count("plots")) && !vm.count("out"))
    throw po::error("--frames, --frames-all, --video and --plots need --out DIR");
  std::filesystem::path out_dir, shown_dir;  // absolute; as given, for messages
  if (vm.count("out")) {
    out_dir = CheckOutFolder(vm["out"].as<std::string>(), /*replaces_run=*/true);
    shown_dir = vm["out"].as<std::string>();
  }

  const auto scene = scenes::LoadSceneRef(spec.scene);
  if (vm["backend"].defaulted() && !scene->world.present && sim::PlantNeedsWorld(spec.backend)) {
    // A scene without a world (chainN, flows only) has one backend that can run it:
    // the default is for scenes with bodies, not a requirement.
    spec.backend = "analytic";
    if (!quiet) std::cerr << "solve: " << spec.scene << " has no world: section; using --backend analytic\n";
  }
  try {
    // Bad --config / --set: exit 2 before any work.
    const bool parallel_batches = experiment::ResolveConfig(*scene, spec).trainer.batches == "parallel";
    if (threads > 1 && !parallel_batches)
      std::cerr << "solve: --threads " << threads
                << " has no effect without parallel_batches (trials build on each other one by one); "
                   "--set parallel_batches=true runs a batch's trials at once\n";
  } catch (const std::invalid_argument& e) {
    throw po::error(e.what());
  }
  if ((vm.count("frames") || vm.count("frames-all")) && !scene->world.present)
    throw po::error("--frames and --frames-all need a scene with a world: section");
  // The outputs as a set: locked, written into a staging folder beside --out, swapped
  // into place at the end (app/run_folder.h). Everything of an earlier run is replaced.
  std::optional<OutputLock> lock;
  std::optional<StagedRun> staged;
  std::filesystem::path stage;
  if (!out_dir.empty()) {
    lock.emplace(out_dir);
    staged.emplace(*lock, std::set<std::string>{"summary.json", "trace.jsonl", "trajectory.csv", "frames", "frames_all",
                                                "video.mp4", "plots"});
    stage = staged->path();
  }

  const auto& sga = scene->sga;
  experiment::ExecuteOptions run_options;
  run_options.trial_threads = threads;
  int trials_rendered = 0;
  if (vm.count("frames-all")) {
    run_options.on_trial = [&](int iteration, int edge, int trial, const std::vector<sim::TrajectoryPoint>& points) {
      ThrowIfStopped();
      if (points.empty()) return;
      std::ostringstream name;
      name << std::setfill('0') << std::setw(3) << iteration << "_" << sga.states[sga.edges[edge].from].name << "-"
           << sga.states[sga.edges[edge].to].name << "_" << std::setw(4) << trial;
      // Names come from the scene: no '/' or '..' may take a folder outside frames_all.
      std::string folder = name.str();
      for (char& c : folder)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '+') c = '_';
      RenderTrajectory(*scene, points, (stage / "frames_all" / folder).string(), frame_options);
      ++trials_rendered;
    };
  }
  // Every control step polls the stop flag: a signal ends the run within one step.
  run_options.stop = StopFlag();
  ProgressLine progress(!quiet);
  const auto start = std::chrono::steady_clock::now();
  const auto wall_so_far = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  if (progress.enabled())
    run_options.on_progress = [&](const learning::RunProgress& p) {
      std::ostringstream line;
      line << "iteration " << p.iteration << "/" << p.max_iterations << ", subtask " << p.subtask + 1 << "/"
           << p.subtasks << " " << sga.states[sga.edges[p.edge].from].name << " -> "
           << sga.states[sga.edges[p.edge].to].name << ": " << p.trials << (p.trials == 1 ? " trial, " : " trials, ")
           << p.steps << " steps, " << std::fixed << std::setprecision(1) << p.sim_seconds << " s simulated, "
           << DurationText(wall_so_far());
      progress.Show(line.str(), p.trials == 0);
    };
  run_options.on_iteration = [&](const learning::IterationRecord& it) {
    ThrowIfStopped();  // between iterations: a stop signal ends the run here
    progress.Clear();  // stdout may be the same terminal
    if (!quiet) {
      std::cout << "iteration " << it.iteration << ": sequence " << SequenceText(sga, it.sequence) << "\n";
      PrintValueTable(std::cout, sga, {it.values}, {it.sequence}, {"W^" + std::to_string(it.iteration - 1)});
      for (const auto& sub : it.subtasks)
        std::cout << "  " << sga.states[sga.edges[sub.edge].from].name << " -> "
                  << sga.states[sga.edges[sub.edge].to].name << ": " << learning::ToString(sub.outcome) << " ("
                  << sub.trials << (sub.trials == 1 ? " trial, " : " trials, ") << StepsText(sub)
                  << (sub.input_scale < 1 ? ", input bound x" + FormatScale(sub.input_scale) : std::string())
                  << "), target "
                  << (sub.target.size() ? VectorText(sub.target) : "-") << ", end " << VectorText(sub.end) << "\n";
    }
  };
  const experiment::RunOutput output = experiment::Execute(scene, spec, run_options);
  progress.Clear();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const learning::SolveResult& result = output.result();

  // Formatted apart: std::fixed and the precision must not stay set on std::cout (a
  // later "--fps 0.5" printed as "0 fps").
  std::ostringstream line;
  line << std::setprecision(4) << (result.solved ? "SOLVED" : "NOT SOLVED") << ": " << ToString(result.status)
            << (result.infeasible_reason.empty() ? "" : " (" + result.infeasible_reason + ")") << "; seed " << spec.seed << ", config " << output.config.name << ", backend " << spec.backend << ", "
            << result.iterations << (result.iterations == 1 ? " iteration" : " iterations") << ", sequence "
            << SequenceText(sga, result.sequence) << ", final state " << VectorText(result.final_state) << " (error "
            << result.final_error << "), " << result.sim_steps << " steps, " << result.sim_seconds
            << " s simulated (" << result.td_samples << " learning, " << result.validation_steps << " validation, "
            << result.execution_steps << " executed; the last execution " << result.last_execution_steps
            << " steps, " << result.last_execution_seconds << " s), " << wall << " s wall, " << std::fixed
            << std::setprecision(0) << (wall > 0 ? result.sim_steps / wall : 0.0) << " steps/s, trace "
            << output.trace_hash << "\n";
  std::cout << line.str();

  if (!out_dir.empty()) {
    experiment::WriteFileAtomically(stage / "trace.jsonl", output.trace_text);
    experiment::WriteFileAtomically(stage / "trajectory.csv", output.trajectory_text);
    experiment::WriteFileAtomically(stage / "summary.json", experiment::SummaryJson(output, wall).dump(2) + "\n");
    if (vm.count("frames") || vm.count("frames-all") || vm.count("video"))
      WriteFrames(*scene, result.trajectory, stage, shown_dir, frame_options);
    if (vm.count("frames-all"))
      std::cout << "frames-all: " << trials_rendered << " trials in " << (shown_dir / "frames_all").string() << "\n";
    if (vm.count("plots"))
      std::cout << WritePlots(*scene, sga, *output.run, result, (stage / "plots").string(), (shown_dir / "plots").string())
                << "\n";
    ThrowIfStopped();  // the last moment a stop signal keeps the old run
    staged->Commit();
  }
  return result.solved ? 0 : 3;
}

}  // namespace anticipate::app
