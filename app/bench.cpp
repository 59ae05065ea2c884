// `anticipate bench`: a sweep plus an aggregation. The sweep is a list of RunSpecs
// (scene or family instance x backend x configuration x planner x --grid values x
// seed), run by the thread executor, one JSON line per run in DIR/runs.jsonl; the
// tables are computed from those records (experiment/aggregate.h), so `anticipate
// aggregate DIR/runs.jsonl` gives the same tables from the file alone.
#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <memory>
#include <sstream>
#include <thread>

#include "app/commands.h"
#include "app/run_folder.h"
#include "experiment/aggregate.h"
#include "experiment/atomic_file.h"
#include "experiment/execute.h"
#include "experiment/executor.h"
#include "experiment/family_report.h"
#include "scenes/families.h"
#include "sim/plants.h"

namespace po = boost::program_options;
using nlohmann::json;

namespace anticipate::app {
namespace {

std::vector<int> SplitInts(const std::string& option, const std::string& list, int lo, int hi) {
  std::vector<int> out;
  for (const auto& item : SplitList(list)) {
    // The whole item, decimal digits (no spaces, no wrap-around): from_chars.
    int v = 0;
    const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (error != std::errc() || end != item.data() + item.size() || v < lo || v > hi)
      throw po::error(option + ": '" + item + "' is not an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
    out.push_back(v);
  }
  return out;
}

std::string Shortest(double v) {
  std::ostringstream o;
  o << std::setprecision(17) << v;
  return o.str();
}

// --grid a=1,2 --grid b=x,y: every combination, as overrides and a variant label.
std::vector<std::pair<std::vector<std::pair<std::string, std::string>>, std::string>> GridCombinations(
    const std::vector<std::pair<std::string, std::string>>& grid) {
  std::vector<std::pair<std::vector<std::pair<std::string, std::string>>, std::string>> combos = {{{}, ""}};
  for (const auto& [name, list] : grid) {
    const auto values = SplitList(list);
    if (values.empty()) throw po::error("--grid " + name + "=: no values");
    std::vector<std::pair<std::vector<std::pair<std::string, std::string>>, std::string>> next;
    for (const auto& [overrides, label] : combos)
      for (const auto& v : values) {
        auto o = overrides;
        o.emplace_back(name, v);
        next.emplace_back(o, label + (label.empty() ? "" : ",") + name + "=" + v);
      }
    combos = std::move(next);
  }
  return combos;
}

// The bench's state: the scenes, the executor, the records and where they go.
class Bench {
 public:
  Bench(int threads, const std::filesystem::path& out_dir) : threads_(threads) {
    if (!out_dir.empty()) writer_ = std::make_unique<experiment::LineWriter>(out_dir / "runs.jsonl", false);
  }

  // Runs one group of specs on `threads` threads and prints its row(s).
  void Group(const std::vector<experiment::RunSpec>& specs, int threads, const std::string& label) {
    const bool tty = isatty(STDERR_FILENO);
    int done = 0;
    const auto sink = [&](const experiment::RunRecord& r) {
      experiment::RunRecord record = r;
      record.index = static_cast<int>(records_.size());
      if (writer_) writer_->Append(experiment::ToJson(record).dump());
      records_.push_back(std::move(record));
      if (tty) std::cerr << "\r" << label << " " << ++done << "/" << specs.size() << "   " << std::flush;
    };
    const std::size_t first = records_.size();
    experiment::ThreadExecutor executor(threads);
    executor.Run(specs, [&](const experiment::RunSpec& spec) { return RunOne(spec); }, sink);
    if (tty) std::cerr << "\r" << std::string(80, ' ') << "\r";
    const std::vector<experiment::RunRecord> group(records_.begin() + static_cast<long>(first), records_.end());
    for (const auto& row : experiment::AggregateRows(group)) experiment::PrintRow(std::cout, row);
  }

  const std::vector<experiment::RunRecord>& records() const { return records_; }
  int threads() const { return threads_; }
  experiment::SceneCache& scenes() { return scenes_; }

 private:
  experiment::RunRecord RunOne(const experiment::RunSpec& spec) {
    const experiment::SceneEntry& entry = scenes_.Get(spec.scene);
    experiment::ExecuteOptions options;
    options.routes = entry.routes;  // one route check per scene, not per run
    experiment::RunOutput out = experiment::Execute(entry.scene, spec, options);
    experiment::Tag(out.record, entry);
    return out.record;
  }

  int threads_;
  std::unique_ptr<experiment::LineWriter> writer_;
  experiment::SceneCache scenes_;
  std::vector<experiment::RunRecord> records_;
};

std::vector<experiment::RunSpec> Seeds(experiment::RunSpec base, int seeds) {
  std::vector<experiment::RunSpec> specs;
  for (int s = 1; s <= seeds; ++s) {
    base.seed = static_cast<std::uint64_t>(s);
    specs.push_back(base);
  }
  return specs;
}

}  // namespace

int RunBench(const std::vector<std::string>& args) {
  po::options_description options("options");
  options.add_options()("help,h", "show this help")(
      "scenes", po::value<std::string>()->default_value("scenes/paper_arm2dof.yaml,scenes/paper_arm1dof.yaml"),
      "comma-separated scene files or family instances")(
      "family", po::value<std::string>(), "a task family instead of --scenes: instances 0..N-1 of --split")(
      "split", po::value<std::string>()->default_value("test"), "with --family: train | test")(
      "instances", po::value<int>()->default_value(50), "with --family: how many instances")(
      "backends", po::value<std::string>()->default_value("bullet,analytic"), ("of: " + sim::PlantNameList()).c_str())(
      "configs", po::value<std::string>()->default_value("default,paper"), "named configurations")(
      "planners", po::value<std::string>()->default_value("value_iteration,random,dirl"), "upper-layer planners")(
      "set", po::value<std::vector<std::string>>()->composing(), "learner setting NAME=VALUE for every run (repeatable)")(
      "grid", po::value<std::vector<std::string>>()->composing(),
      "learner setting NAME=V1,V2,... swept: every combination is a group (repeatable)")(
      "variant", po::value<std::string>(), "a label for this sweep's groups in the tables (e.g. what --set changed)")(
      "seeds", po::value<int>()->default_value(20), "seeds 1..N per group")(
      "threads", po::value<int>()->default_value(1), "runs in parallel (one world each); > 1 also times 1 thread")(
      "rbf-centres", po::value<std::string>()->default_value("5,8,12"), "scaling: RBF centres per dimension")(
      "chains", po::value<std::string>()->default_value("2,4,8,16,32"), "scaling: chain scenes of these lengths")(
      "time-steps", po::value<std::string>()->default_value("60,120,240"), "scaling: control steps per second")(
      "no-scaling", "skip the scaling runs")("quick", "a smoke run in well under a minute (what CI runs)")(
      "out", po::value<std::string>(), "write runs.jsonl, bench.json and bench.csv into this folder");
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(options).run(), vm);
  po::notify(vm);
  if (vm.count("help")) {
    std::cout << "usage: anticipate bench [options]\nSolves every scene x backend x configuration x planner for seeds "
                 "1..N and\nprints success rate, iterations, experience, time to solve and memory side by side.\n"
                 "With --family, the scenes are a family's instances and a per-family report follows.\n\n"
              << options;
    return 0;
  }
  const bool quick = vm.count("quick") > 0;
  int seeds = vm["seeds"].as<int>();
  const int threads = vm["threads"].as<int>();
  if (seeds < 1 || seeds > 10000) throw po::error("--seeds must be in 1..10000");
  if (threads < 1 || threads > 256) throw po::error("--threads must be in 1..256");
  auto configs = SplitList(vm["configs"].as<std::string>());
  auto planners = SplitList(vm["planners"].as<std::string>());
  const auto backends = SplitList(vm["backends"].as<std::string>());
  for (const auto& b : backends)
    if (std::ranges::find(sim::PlantNames(), b) == sim::PlantNames().end())
      throw po::error("--backends: unknown backend '" + b + "' (available: " + sim::PlantNameList() + ")");
  for (const auto& p : planners)
    if (std::ranges::find(learning::PlannerNames(), p) == learning::PlannerNames().end())
      throw po::error("--planners: unknown planner '" + p + "'");
  auto centres = SplitInts("--rbf-centres", vm["rbf-centres"].as<std::string>(), 2, 64);
  auto chains = SplitInts("--chains", vm["chains"].as<std::string>(), 2, 1000);
  auto rates = SplitInts("--time-steps", vm["time-steps"].as<std::string>(), 10, 10000);
  const auto sets = ParseSettingList(vm, "set");
  const auto grid = GridCombinations(ParseSettingList(vm, "grid"));
  const bool family_mode = vm.count("family") > 0;
  std::vector<std::string> scene_refs;
  if (family_mode) {
    const std::string family = vm["family"].as<std::string>();
    const int instances = vm["instances"].as<int>();
    if (instances < 1 || instances > 100000) throw po::error("--instances must be in 1..100000");
    try {
      scenes::FindFamily(family);
      scenes::ParseSplit(vm["split"].as<std::string>());
    } catch (const std::invalid_argument& e) {
      throw po::error(e.what());
    }
    for (int k = 0; k < instances; ++k)
      scene_refs.push_back(family + ":" + vm["split"].as<std::string>() + ":" + std::to_string(k));
  } else {
    scene_refs = SplitList(vm["scenes"].as<std::string>());
  }
  if (quick) {
    seeds = std::min(seeds, 2);
    configs = {"default"};
    centres = {5, 8};
    chains = {2, 4};
    rates = {120};
  }
  std::filesystem::path out_dir;
  if (vm.count("out")) {  // checked before any work: a bad folder must not cost a whole benchmark
    out_dir = vm["out"].as<std::string>();
    if (out_dir.empty()) throw po::error("--out must name a folder");
    if (std::filesystem::exists(out_dir) && !std::filesystem::is_directory(out_dir))
      throw po::error("--out '" + out_dir.string() + "' exists and is not a folder");
    std::filesystem::create_directories(out_dir);
  }
  std::optional<OutputLock> lock;  // one sweep at a time into a folder: exit 5 for a second
  if (!out_dir.empty()) lock.emplace(out_dir);

  Bench bench(threads, out_dir);
  // Load (and check) every scene first: a bad file or setting fails before any run.
  for (const auto& ref : scene_refs) {
    const auto& scene = *bench.scenes().Get(ref).scene;
    for (const auto& c : configs) {
      experiment::RunSpec probe;
      probe.scene = ref;
      probe.config = c;
      probe.overrides = sets;
      for (const auto& [overrides, label] : grid) {
        auto p = probe;
        p.overrides.insert(p.overrides.end(), overrides.begin(), overrides.end());
        try {
          experiment::ResolveConfig(scene, p);
        } catch (const std::invalid_argument& e) {
          throw po::error(e.what());
        }
      }
    }
  }

  experiment::PrintHeader(std::cout);
  for (const auto& ref : scene_refs) {
    const auto& scene = *bench.scenes().Get(ref).scene;
    for (const auto& backend : backends) {
      if (sim::PlantNeedsWorld(backend) && !scene.world.present) continue;
      for (const auto& config : configs)
        for (const auto& planner : planners)
          for (const auto& [overrides, label] : grid) {
            experiment::RunSpec base;
            base.scene = ref;
            base.backend = backend;
            base.config = config;
            base.overrides = sets;
            base.overrides.emplace_back("planner", planner);
            base.overrides.insert(base.overrides.end(), overrides.begin(), overrides.end());
            if (quick) base.overrides.emplace_back("max_iterations", "4");
            const std::string name = vm.count("variant") ? vm["variant"].as<std::string>() : "";
            base.variant = name.empty() && label.empty() ? "-" : name + (name.empty() || label.empty() ? "" : ",") + label;
            bench.Group(Seeds(base, seeds), threads, scene.name + " " + backend + " " + config + " " + planner);
          }
    }
  }

  if (!family_mode && threads > 1 && !scene_refs.empty()) {
    // The same seeds on one thread and on `threads`.
    const auto& scene = *bench.scenes().Get(scene_refs.front()).scene;
    experiment::RunSpec base;
    base.scene = scene_refs.front();
    base.backend = scene.world.present ? "bullet" : "analytic";
    base.overrides = sets;
    const int n = std::max(seeds, 2 * threads);
    base.variant = "threads=1";
    bench.Group(Seeds(base, n), 1, "threads=1");
    base.variant = "threads=" + std::to_string(threads);
    bench.Group(Seeds(base, n), threads, base.variant);
    const json scaling = experiment::AggregateJson(bench.records())["scaling"];
    if (scaling.contains("threads"))
      std::cout << "thread scaling: " << std::setprecision(3) << scaling["threads"]["speedup"].get<double>() << "x with "
                << threads << " threads (" << std::thread::hardware_concurrency() << " hardware threads)\n";
  }
  if (!family_mode && !vm.count("no-scaling") && !scene_refs.empty()) {
    // How time per solved task grows. For centres and time steps TD trials are forced
    // (early_stopping off) so that the learner's own cost shows.
    experiment::RunSpec base;
    base.scene = scene_refs.front();
    base.backend = "analytic";
    base.overrides = sets;
    base.overrides.emplace_back("early_stopping", "false");
    if (quick) base.overrides.emplace_back("max_iterations", "4");
    for (int c : centres) {
      auto spec = base;
      spec.overrides.emplace_back("rbf_centres", std::to_string(c));
      spec.variant = "centres=" + std::to_string(c);
      bench.Group(Seeds(spec, std::min(seeds, 5)), threads, spec.variant);
    }
    for (int r : rates) {
      auto spec = base;
      spec.overrides.emplace_back("time_step", Shortest(1.0 / r));
      spec.variant = "dt=1/" + std::to_string(r);
      bench.Group(Seeds(spec, std::min(seeds, 5)), threads, spec.variant);
    }
    for (int n : chains) {
      experiment::RunSpec spec;
      spec.scene = "chain" + std::to_string(n);  // as shipped: the chain's cost, not TD's
      spec.backend = "analytic";
      spec.overrides = sets;
      spec.overrides.emplace_back("max_iterations", "3");
      spec.variant = "locations=" + std::to_string(n);
      bench.Group(Seeds(spec, std::min(seeds, 3)), threads, spec.variant);
    }
  }

  const auto& records = bench.records();
  std::vector<json> family_rows;
  if (family_mode) {
    family_rows = experiment::FamilyRows(records);
    std::cout << "\n";
    experiment::PrintFamilyReport(std::cout, family_rows);
  }
  if (!out_dir.empty()) {
    json all = experiment::AggregateJson(records);
    if (family_mode) all["families"] = family_rows;
    experiment::WriteFileAtomically(out_dir / "bench.json", all.dump(2) + "\n");
    experiment::WriteFileAtomically(out_dir / "bench.csv", experiment::CsvText(all["rows"]));
    if (family_mode) experiment::WriteFileAtomically(out_dir / "families.md", experiment::FamilyMarkdown(family_rows));
    std::cout << "wrote " << (out_dir / "runs.jsonl").string() << ", " << (out_dir / "bench.json").string() << " and "
              << (out_dir / "bench.csv").string() << "\n";
  }
  const auto failures = experiment::FailureLines(records);
  if (!failures.empty()) {
    std::cerr << "anticipate bench: " << failures.size() << " of " << records.size() << " runs failed:\n";
    for (const auto& f : failures) std::cerr << "  " << f << "\n";
    return 4;
  }
  return 0;
}

int RunAggregate(const std::vector<std::string>& args) {
  po::options_description options("options");
  options.add_options()("help,h", "show this help")(
      "records", po::value<std::vector<std::string>>(), "JSON-lines files of run records (runs.jsonl, shards)")(
      "out", po::value<std::string>(), "write bench.json and bench.csv (and families.md) into this folder");
  po::positional_options_description positional;
  positional.add("records", -1);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(options).positional(positional).run(), vm);
  po::notify(vm);
  if (vm.count("help")) {
    std::cout << "usage: anticipate aggregate RUNS.jsonl... [--out DIR]\nThe bench tables from run records alone.\n\n"
              << options;
    return 0;
  }
  if (!vm.count("records")) throw po::error("missing RUNS.jsonl (see --help)");
  std::vector<experiment::RunRecord> records;
  for (const auto& path : vm["records"].as<std::vector<std::string>>()) {
    int torn = 0;
    auto part = experiment::ReadRecords(path, &torn);
    if (torn) std::cerr << path << ": skipped a torn last line (a run that was cut off)\n";
    records.insert(records.end(), part.begin(), part.end());
  }
  experiment::PrintHeader(std::cout);
  const json all = experiment::AggregateJson(records);
  for (const auto& row : all["rows"]) experiment::PrintRow(std::cout, row);
  const auto family_rows = experiment::FamilyRows(records);
  if (!family_rows.empty()) {
    std::cout << "\n";
    experiment::PrintFamilyReport(std::cout, family_rows);
  }
  if (vm.count("out")) {
    const std::filesystem::path dir = vm["out"].as<std::string>();
    std::filesystem::create_directories(dir);
    json out = all;
    if (!family_rows.empty()) out["families"] = family_rows;
    experiment::WriteFileAtomically(dir / "bench.json", out.dump(2) + "\n");
    experiment::WriteFileAtomically(dir / "bench.csv", experiment::CsvText(all["rows"]));
    if (!family_rows.empty()) experiment::WriteFileAtomically(dir / "families.md", experiment::FamilyMarkdown(family_rows));
  }
  const auto failures = experiment::FailureLines(records);
  for (const auto& f : failures) std::cerr << "failed: " << f << "\n";
  return failures.empty() ? 0 : 4;
}

}  // namespace anticipate::app
