// `anticipate bench`: success rate, iterations, experience and time to solve, per
// scene x backend x configuration x planner over a set of seeds; thread scaling;
// and how the cost grows with RBF centres, chain length and time step.
#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include "app/commands.h"
#include "learning/run.h"
#include "scenes/chain.h"
#include "scenes/scene_loader.h"
#include "sim/plants.h"

namespace po = boost::program_options;
using nlohmann::json;

namespace anticipate::app {
namespace {

struct RunResult {
  bool solved = false;
  int iterations = 0;
  double sim_seconds = 0;
  long steps = 0;          // plant (control) steps
  long physics_steps = 0;  // fixed physics steps (Bullet); = steps on the analytic plant
  double wall = 0;
};

RunResult RunOnce(const scenes::Scene& scene, const std::string& backend, const learning::LearnerConfig& config,
                  std::uint64_t seed) {
  auto automaton = std::make_shared<const sim::HybridAutomaton>(scene.automaton);
  auto sga = std::make_shared<const learning::SubgoalAutomaton>(learning::BuildSubgoalAutomaton(scene.automaton));
  std::unique_ptr<sim::Plant> plant = sim::MakePlant(backend, *automaton, scene.world);
  const auto start = std::chrono::steady_clock::now();
  learning::Run run(std::move(automaton), std::move(sga), config, seed, std::move(plant));
  const auto r = run.Solve();
  RunResult out;
  out.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.solved = r.solved;
  out.iterations = r.iterations;
  out.sim_seconds = r.sim_seconds;
  out.steps = r.sim_steps;
  const sim::PhysicsWorld* physics = run.plant().Physics();
  out.physics_steps = physics ? physics->PhysicsSteps() : r.sim_steps;
  return out;
}

struct Group {
  std::string scene, backend, config, planner, variant;
  std::vector<RunResult> runs;
  double wall_total = 0;     // s, wall clock of the whole group
  long peak_rss_kb = 0;      // process peak so far
};

double Median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

// Runs `seeds` seeds on `threads` threads, one world per run.
Group RunGroup(const scenes::Scene& scene, const std::string& backend, const learning::LearnerConfig& config,
               int seeds, int threads) {
  Group g;
  g.runs.resize(seeds);
  std::atomic<int> next{0};
  const auto start = std::chrono::steady_clock::now();
  auto work = [&] {
    for (int i; (i = next++) < seeds;) g.runs[i] = RunOnce(scene, backend, config, static_cast<std::uint64_t>(i + 1));
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  g.wall_total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  g.peak_rss_kb = usage.ru_maxrss;
  return g;
}

json Summarise(const Group& g) {
  std::vector<double> wall, iterations, sim, steps, physics;
  int solved = 0;
  long all_steps = 0;
  double all_wall = 0;
  for (const auto& r : g.runs) {
    all_steps += r.steps;
    all_wall += r.wall;
    if (!r.solved) continue;
    ++solved;
    wall.push_back(r.wall);
    iterations.push_back(r.iterations);
    sim.push_back(r.sim_seconds);
    steps.push_back(static_cast<double>(r.steps));
    physics.push_back(static_cast<double>(r.physics_steps));
  }
  json j = {{"scene", g.scene}, {"backend", g.backend}, {"config", g.config}, {"planner", g.planner},
            {"variant", g.variant}, {"seeds", g.runs.size()}, {"solved", solved},
            {"iterations_median", Median(iterations)}, {"sim_seconds_median", Median(sim)},
            {"steps_median", Median(steps)}, {"physics_steps_median", Median(physics)}, {"steps_per_second", all_wall > 0 ? all_steps / all_wall : 0.0},
            {"wall_median", Median(wall)},
            {"wall_min", wall.empty() ? NAN : *std::min_element(wall.begin(), wall.end())},
            {"wall_max", wall.empty() ? NAN : *std::max_element(wall.begin(), wall.end())},
            {"wall_total", g.wall_total}, {"peak_rss_mb", g.peak_rss_kb / 1024.0}};
  return j;
}

std::string Cell(double v, int precision) {
  if (std::isnan(v)) return "-";
  std::ostringstream o;
  o << std::fixed << std::setprecision(precision) << v;
  return o.str();
}

void PrintRow(const json& j) {
  std::cout << std::left << std::setw(15) << j["scene"].get<std::string>() << std::setw(9) << j["backend"].get<std::string>()
            << std::setw(8) << j["config"].get<std::string>() << std::setw(16) << j["planner"].get<std::string>()
            << std::setw(18) << j["variant"].get<std::string>() << std::right << std::setw(4) << j["solved"].get<int>()
            << "/" << std::left << std::setw(3) << j["seeds"].get<int>() << std::right << std::setw(6)
            << Cell(j["iterations_median"], 1) << std::setw(10) << Cell(j["sim_seconds_median"], 1) << std::setw(10)
            << Cell(j["steps_median"], 0) << std::setw(10) << Cell(j["physics_steps_median"], 0) << std::setw(10) << Cell(j["steps_per_second"].get<double>() / 1000, 0)
            << std::setw(9) << Cell(j["wall_median"], 3) << std::setw(9) << Cell(j["wall_min"], 3) << std::setw(9)
            << Cell(j["wall_max"], 3) << std::setw(8) << Cell(j["peak_rss_mb"], 0) << std::endl;  // rows as they finish
}

void PrintHeader() {
  std::cout << std::left << std::setw(15) << "scene" << std::setw(9) << "backend" << std::setw(8) << "config"
            << std::setw(16) << "planner" << std::setw(18) << "variant" << std::right << std::setw(8) << "solved"
            << std::setw(6) << "iter" << std::setw(10) << "sim s" << std::setw(10) << "steps" << std::setw(10) << "phys st" << std::setw(10)
            << "kstep/s" << std::setw(9) << "wall med" << std::setw(9) << "min" << std::setw(9) << "max" << std::setw(8)
            << "RSS MB" << "\n";
}

std::vector<std::string> Split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::vector<int> SplitInts(const std::string& option, const std::string& list, int lo, int hi) {
  std::vector<int> out;
  for (const auto& item : Split(list)) {
    std::size_t used = 0;
    int v = 0;
    try {
      v = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || v < lo || v > hi)
      throw po::error(option + ": '" + item + "' is not an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
    out.push_back(v);
  }
  return out;
}

}  // namespace

int RunBench(const std::vector<std::string>& args) {
  po::options_description options("options");
  options.add_options()("help,h", "show this help")(
      "scenes", po::value<std::string>()->default_value("scenes/paper_arm2dof.yaml,scenes/paper_arm1dof.yaml"),
      "comma-separated scene files")(
      "backends", po::value<std::string>()->default_value("bullet,analytic"), "bullet and/or analytic")(
      "configs", po::value<std::string>()->default_value("default,paper"), "default and/or paper")(
      "planners", po::value<std::string>()->default_value("value_iteration,random,dirl"), "upper-layer planners")(
      "seeds", po::value<int>()->default_value(20), "seeds 1..N per group")(
      "threads", po::value<int>()->default_value(1), "runs in parallel (one world each); > 1 also times 1 thread")(
      "rbf-centres", po::value<std::string>()->default_value("5,8,12"), "scaling: RBF centres per dimension")(
      "chains", po::value<std::string>()->default_value("2,4,8,16,32"), "scaling: chain scenes of these lengths")(
      "time-steps", po::value<std::string>()->default_value("60,120,240"), "scaling: control steps per second")(
      "no-scaling", "skip the scaling runs")("quick", "a smoke run in well under a minute (what CI runs)")(
      "out", po::value<std::string>(), "write bench.json and bench.csv into this folder");
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(options).run(), vm);
  po::notify(vm);
  if (vm.count("help")) {
    std::cout << "usage: anticipate bench [options]\nSolves every scene x backend x configuration x planner for seeds "
                 "1..N and\nprints success rate, iterations, experience, time to solve and memory side by side.\n\n"
              << options;
    return 0;
  }
  const bool quick = vm.count("quick") > 0;
  int seeds = vm["seeds"].as<int>(), threads = vm["threads"].as<int>();
  if (seeds < 1 || seeds > 10000) throw po::error("--seeds must be in 1..10000");
  if (threads < 1 || threads > 256) throw po::error("--threads must be in 1..256");
  auto configs = Split(vm["configs"].as<std::string>());
  auto planners = Split(vm["planners"].as<std::string>());
  auto backends = Split(vm["backends"].as<std::string>());
  for (const auto& b : backends)
    if (std::ranges::find(sim::PlantNames(), b) == sim::PlantNames().end())
      throw po::error("--backends: unknown backend '" + b + "'");
  for (const auto& c : configs)
    if (c != "default" && c != "paper") throw po::error("--configs: unknown configuration '" + c + "'");
  auto centres = SplitInts("--rbf-centres", vm["rbf-centres"].as<std::string>(), 2, 64);
  auto chains = SplitInts("--chains", vm["chains"].as<std::string>(), 2, 1000);
  auto rates = SplitInts("--time-steps", vm["time-steps"].as<std::string>(), 10, 10000);
  if (quick) {
    seeds = std::min(seeds, 2);
    configs = {"default"};
    centres = {5, 8};
    chains = {2, 4};
    rates = {120};
  }
  std::vector<scenes::Scene> scene_list;
  for (const auto& path : Split(vm["scenes"].as<std::string>())) scene_list.push_back(*scenes::LoadScene(path));

  const bool tty = isatty(STDERR_FILENO);
  std::vector<json> rows;
  PrintHeader();
  auto record = [&](Group g) {
    json j = Summarise(g);
    PrintRow(j);
    rows.push_back(j);
    return j;
  };
  auto group = [&](const scenes::Scene& scene, const std::string& backend, learning::LearnerConfig config,
                   const std::string& config_name, const std::string& variant, int n) {
    if (tty) std::cerr << "\r" << scene.name << " " << backend << " " << config_name << " " << config.planner << " " << variant << "...   " << std::flush;
    Group g = RunGroup(scene, backend, config, n, threads);
    if (tty) std::cerr << "\r" << std::string(80, ' ') << "\r";
    g.scene = scene.name;
    g.backend = backend;
    g.config = config_name;
    g.planner = config.planner;
    g.variant = variant;
    return record(std::move(g));
  };
  for (const auto& scene : scene_list)
    for (const auto& backend : backends) {
      if (sim::PlantNeedsWorld(backend) && !scene.world.present) continue;
      for (const auto& config_name : configs)
        for (const auto& planner : planners) {
          learning::LearnerConfig config = scene.Config(config_name);
          config.planner = planner;
          config.Validate();
          if (quick) config.max_iterations = std::min(config.max_iterations, 4);
          group(scene, backend, config, config_name, "-", seeds);
        }
    }

  json scaling = json::object();
  if (threads > 1 && !scene_list.empty()) {
    // The same seeds on one thread and on `threads`, analytic and Bullet alike.
    const auto& scene = scene_list.front();
    const std::string backend = scene.world.present ? "bullet" : "analytic";
    learning::LearnerConfig config = scene.Config("default");
    const int n = std::max(seeds, 2 * threads);
    const int saved = threads;
    threads = 1;
    const json one = group(scene, backend, config, "default", "threads=1", n);
    threads = saved;
    const json many = group(scene, backend, config, "default", "threads=" + std::to_string(threads), n);
    const double speedup = one["wall_total"].get<double>() / many["wall_total"].get<double>();
    std::cout << "thread scaling: " << std::setprecision(3) << speedup << "x with " << threads << " threads ("
              << std::thread::hardware_concurrency() << " hardware threads)\n";
    scaling["threads"] = {{"threads", threads}, {"speedup", speedup}, {"hardware_threads", std::thread::hardware_concurrency()}};
  }
  if (!vm.count("no-scaling") && !scene_list.empty()) {
    // How time per solved task grows. For centres and time steps TD trials are forced
    // (early_stopping off) so that the learner's own cost shows.
    const auto& scene = scene_list.front();
    for (int c : centres) {
      learning::LearnerConfig config = scene.Config("default");
      config.rbf_centres = c;
      config.early_stopping = false;
      if (quick) config.max_iterations = std::min(config.max_iterations, 4);
      group(scene, "analytic", config, "default", "centres=" + std::to_string(c), std::min(seeds, 5));
    }
    for (int r : rates) {
      learning::LearnerConfig config = scene.Config("default");
      config.time_step = 1.0 / r;
      config.early_stopping = false;
      if (quick) config.max_iterations = std::min(config.max_iterations, 4);
      group(scene, "analytic", config, "default", "dt=1/" + std::to_string(r), std::min(seeds, 5));
    }
    for (int n : chains) {
      const auto compiled = scenes::Compile(scenes::ChainSceneSpec(n), "chain" + std::to_string(n));
      const scenes::Scene& chain = *compiled;
      learning::LearnerConfig config = chain.Config("default");  // as shipped: the chain's cost, not TD's
      config.max_iterations = 3;
      group(chain, "analytic", config, "default", "locations=" + std::to_string(n), std::min(seeds, 3));
    }
  }

  if (vm.count("out")) {
    const std::filesystem::path dir = vm["out"].as<std::string>();
    std::filesystem::create_directories(dir);
    json all = {{"rows", rows}, {"scaling", scaling}, {"hardware_threads", std::thread::hardware_concurrency()}};
    std::ofstream(dir / "bench.json.tmp") << all.dump(2) << "\n";
    std::filesystem::rename(dir / "bench.json.tmp", dir / "bench.json");
    std::ofstream csv(dir / "bench.csv.tmp");
    const char* keys[] = {"scene", "backend", "config", "planner", "variant", "seeds", "solved", "iterations_median",
                          "sim_seconds_median", "steps_median", "physics_steps_median", "steps_per_second", "wall_median", "wall_min", "wall_max",
                          "wall_total", "peak_rss_mb"};
    for (std::size_t k = 0; k < std::size(keys); ++k) csv << (k ? "," : "") << keys[k];
    csv << "\n";
    for (const auto& row : rows) {
      for (std::size_t k = 0; k < std::size(keys); ++k) {
        const json& v = row[keys[k]];
        csv << (k ? "," : "") << (v.is_string() ? v.get<std::string>() : v.is_null() ? "" : v.dump());
      }
      csv << "\n";
    }
    csv.close();
    std::filesystem::rename(dir / "bench.csv.tmp", dir / "bench.csv");
    std::cout << "wrote " << (dir / "bench.json").string() << " and " << (dir / "bench.csv").string() << "\n";
  }
  return 0;
}

}  // namespace anticipate::app
