// `anticipate bench`: a sweep plus an aggregation. The sweep is a list of RunSpecs
// (scene or family instance x backend x configuration x planner x --grid values x
// seed), run by the thread executor (or, under mpirun, the MPI executor; --shard
// takes one slice, --resume skips what is recorded), one JSON line per run in DIR/runs.jsonl; the
// tables are computed from those records (experiment/aggregate.h), so `anticipate
// aggregate DIR/runs.jsonl` gives the same tables from the file alone.
#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <deque>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <optional>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

#include "app/commands.h"
#include "app/progress.h"
#include "app/run_folder.h"
#include "app/stop.h"
#include "experiment/ablation.h"
#include "experiment/aggregate.h"
#include "experiment/atomic_file.h"
#include "experiment/execute.h"
#include "experiment/executor.h"
#include "experiment/family_report.h"
#include "experiment/sweep.h"
#ifdef ANTICIPATE_HAVE_MPI
#include "experiment/mpi_executor.h"
#endif
#include "scenes/families.h"
#include "sim/names.h"
#include "sim/plants.h"
#include "sim/simulator.h"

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

// `v` with `digits` significant digits, leaving std::cout's precision alone.
std::string FormatG(double v, int digits) {
  std::ostringstream o;
  o << std::setprecision(digits) << v;
  return o.str();
}

// --ablation's modes when it names none, as the sweep model gives them.
std::string DefaultModes() {
  std::string out;
  for (const auto& m : experiment::DefaultAblationModes()) out += (out.empty() ? "" : ",") + m;
  return out;
}

// A sweep option the experiment refuses is a command-line error (exit 2).
template <class F>
auto Checked(F&& f) {
  try {
    return f();
  } catch (const experiment::SweepError& e) {
    throw po::error(e.what());
  }
}

// Runs a batch of specs: the thread executor, or the MPI executor on rank 0.
using BatchRunner = std::function<void(const std::vector<experiment::RunSpec>&, int threads,
                                       const experiment::RunFunction&, const experiment::RecordSink&)>;

// The bench's sweep: groups of specs (each group prints its table rows), which this
// process runs (its shard, less what --resume finds recorded), and the records.
// Consecutive groups with the same thread count run as one batch, so the executor
// schedules across groups (a family sweep is one batch).
class Bench {
 public:
  // `alone`: a batch of its own (a timed comparison must not share the pool).
  void Add(const std::vector<experiment::RunSpec>& specs, int threads, const std::string& label, bool alone = false) {
    groups_.push_back({label, threads, alone, specs_.size(), specs.size()});
    specs_.insert(specs_.end(), specs.begin(), specs.end());
  }

  // Keeps the specs whose index k in the whole sweep has k % n == i.
  void Shard(int i, int n) {
    selected_.assign(specs_.size(), false);
    for (std::size_t k = 0; k < specs_.size(); ++k) selected_[k] = static_cast<int>(k % n) == i;
  }
  std::size_t Selected() const { return static_cast<std::size_t>(std::ranges::count(selected_, true)); }

  // Takes the records already in `path` (matched by spec key, not by line: a record
  // counts for the first selected spec with its key that has none yet). A torn last
  // line is cut off, so that appending continues after the last whole record.
  // Returns how many matched; `unmatched` counts records of no spec in this sweep.
  std::size_t Resume(const std::filesystem::path& path, std::size_t* unmatched) {
    int torn = 0;
    std::size_t valid = 0;
    auto existing = experiment::ReadRecords(path.string(), &torn, &valid);
    if (torn) {
      std::cerr << path.string() << ": cut off a torn last line (its run is done again)\n";
      std::filesystem::resize_file(path, valid);
    }
    std::map<std::string, std::deque<experiment::RunRecord>> by_key;
    for (auto& r : existing) by_key[experiment::SpecKey(r.spec)].push_back(std::move(r));
    std::size_t matched = 0;
    for (std::size_t k = 0; k < specs_.size(); ++k) {
      if (!selected_[k]) continue;
      auto it = by_key.find(experiment::SpecKey(specs_[k]));
      if (it == by_key.end() || it->second.empty()) continue;
      Keep(k, std::move(it->second.front()));
      it->second.pop_front();
      ++matched;
    }
    *unmatched = 0;
    for (const auto& [key, left] : by_key) *unmatched += left.size();
    return matched;
  }

  // Runs every selected spec without a record, batch by batch; appends each record
  // to `writer` (when given) as it reaches the sink, in spec order within a batch.
  // With `print`, each group's rows follow its batch. `progress` shows each run done,
  // with an estimate of the time left from the mean wall time per run so far.
  void Execute(const BatchRunner& runner, experiment::LineWriter* writer, bool print, ProgressLine& progress) {
    std::size_t total = 0, finished = 0;
    for (std::size_t k = 0; k < specs_.size(); ++k) total += selected_[k] && !present_[k];
    const double started = experiment::SteadySeconds();
    for (std::size_t g = 0; g < groups_.size();) {
      std::size_t end = g + 1;
      while (end < groups_.size() && !groups_[g].alone && !groups_[end].alone && groups_[end].threads == groups_[g].threads)
        ++end;
      std::vector<experiment::RunSpec> todo;
      std::vector<std::size_t> where;  // index in the whole sweep of each todo spec
      for (std::size_t k = groups_[g].first; k < groups_[end - 1].first + groups_[end - 1].count; ++k)
        if (selected_[k] && !present_[k]) {
          todo.push_back(specs_[k]);
          where.push_back(k);
        }
      std::size_t done = 0;
      const std::string label = groups_[g].label + (end > g + 1 ? " ..." : "");
      const auto show = [&](bool force) {
        const double elapsed = experiment::SteadySeconds() - started;
        std::ostringstream line;
        line << finished << "/" << total << " runs (" << label << " " << done << "/" << todo.size() << "), "
             << DurationText(elapsed);
        if (finished > 0 && finished < total)
          line << ", about " << DurationText(elapsed / static_cast<double>(finished) * static_cast<double>(total - finished))
               << " left";
        progress.Show(line.str(), force);
      };
      const auto sink = [&](const experiment::RunRecord& r) {
        experiment::RunRecord record = r;
        record.index = static_cast<int>(where.at(static_cast<std::size_t>(r.index)));
        if (writer) writer->Append(experiment::ToJson(record).dump());
        Keep(static_cast<std::size_t>(record.index), std::move(record));
        ++done;
        ++finished;
        show(false);
      };
      if (!todo.empty()) {
        show(true);
        runner(todo, groups_[g].threads, [&](const experiment::RunSpec& s) { return RunOne(s); }, sink);
      }
      progress.Clear();  // the rows go to stdout, maybe the same terminal
      if (print)
        for (; g < end; ++g) {
          std::vector<experiment::RunRecord> group;
          for (std::size_t k = groups_[g].first; k < groups_[g].first + groups_[g].count; ++k)
            if (present_[k]) group.push_back(records_[k]);
          for (const auto& row : experiment::AggregateRows(group)) experiment::PrintRow(std::cout, row);
        }
      g = end;
    }
  }

  // The records present (resumed or run), in sweep order.
  std::vector<experiment::RunRecord> Records() const {
    std::vector<experiment::RunRecord> out;
    for (std::size_t k = 0; k < specs_.size(); ++k)
      if (present_[k]) out.push_back(records_[k]);
    return out;
  }

  std::size_t size() const { return specs_.size(); }
  experiment::SceneCache& scenes() { return scenes_; }

  experiment::RunRecord RunOne(const experiment::RunSpec& spec) { return experiment::RunCached(scenes_, spec, StopFlag()); }

  // Called once all groups are added.
  void Seal() {
    selected_.assign(specs_.size(), true);
    present_.assign(specs_.size(), false);
    records_.assign(specs_.size(), {});
  }

 private:
  struct Group {
    std::string label;
    int threads;
    bool alone;
    std::size_t first, count;  // into specs_
  };
  void Keep(std::size_t k, experiment::RunRecord record) {
    records_[k] = std::move(record);
    records_[k].index = static_cast<int>(k);
    present_[k] = true;
  }

  std::vector<Group> groups_;
  std::vector<experiment::RunSpec> specs_;
  std::vector<bool> selected_, present_;
  std::vector<experiment::RunRecord> records_;
  experiment::SceneCache scenes_;
};

}  // namespace

int RunBench(const std::vector<std::string>& args) {
  InstallStopHandlers();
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
      "set", po::value<std::vector<std::string>>()->composing(), "learner setting NAME=VALUE for every run (repeatable, each NAME once)")(
      "grid", po::value<std::vector<std::string>>()->composing(),
      "learner setting NAME=V1,V2,... swept: every combination is a group (repeatable, each NAME once)")(
      "variant", po::value<std::string>(), "a label for this sweep's groups in the tables (e.g. what --set changed)")(
      "ablation", po::value<std::string>()->implicit_value(DefaultModes()),
      "every group three ways on the same instances and seeds: model only (td_learning=false, model_refit=false), "
      "learning only (model_prior=false, model_refit=false) and both (all three on); or the comma-separated modes "
      "given, of model-only, model+refit, model+td (the model with one kind of learning), learning-only, both; an "
      "ablation table follows")(
      "seeds", po::value<int>()->default_value(20), "seeds 1..N per group")(
      "threads", po::value<int>()->default_value(1), "runs in parallel (one world each); > 1 also times 1 thread")(
      "rbf-centres", po::value<std::string>()->default_value("5,8,12"), "scaling: RBF centres per dimension")(
      "chains", po::value<std::string>()->default_value("2,4,8,16,32"), "scaling: chain scenes of these lengths")(
      "time-steps", po::value<std::string>()->default_value("60,120,240"), "scaling: control steps per second")(
      "no-scaling", "skip the scaling runs")("quick", "a smoke run in well under a minute (what CI runs)")(
      "out", po::value<std::string>(), "write runs.jsonl, bench.json and bench.csv into this folder")(
      "shard", po::value<std::string>(), "I/N: run only the specs whose index k in the sweep has k % N == I")(
      "resume", "with --out: keep the records already in DIR/runs.jsonl and run only the rest")(
      "quiet,q", "no progress line on stderr (there is none unless stderr is a terminal)");
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(options).run(), vm);
  po::notify(vm);
  if (vm.count("help")) {
    std::cout << "usage: anticipate bench [options]\nSolves every scene x backend x configuration x planner for seeds "
                 "1..N and\nprints success rate, iterations, experience, time to solve and memory side by side.\n"
                 "With --family, the scenes are a family's instances and a per-family report follows.\n"
                 "Under mpirun (Open MPI: OMPI_COMM_WORLD_SIZE is set) the runs are spread over the ranks;\n"
                 "rank 0 writes the records and the tables (see docs/cluster.md).\n\n"
              << options;
    return 0;
  }
  const auto [shard_i, shard_n] = vm.count("shard") ? Checked([&] { return experiment::ParseShard(vm["shard"].as<std::string>()); })
                                                     : std::pair{0, 1};
  const bool resume = vm.count("resume") > 0;
  if (resume && !vm.count("out")) throw po::error("--resume needs --out DIR (it reads DIR/runs.jsonl)");
  // Started by mpirun: rank 0 leads (files, tables), the other ranks only run specs.
  const int mpirun_size = experiment::MpirunSize();
#ifdef ANTICIPATE_HAVE_MPI
  const bool use_mpi = mpirun_size > 0;
#else
  if (mpirun_size > 1)
    throw po::error("started by mpirun with " + std::to_string(mpirun_size) +
                    " processes, but this anticipate is built without MPI (ANTICIPATE_MPI=OFF); each would run the "
                    "whole sweep: build with libopenmpi-dev, or run --shard I/N per process");
  const bool use_mpi = false;
#endif
  const bool lead = !use_mpi || experiment::MpirunRank() == 0;

  // The sweep as data (experiment/sweep.h): the same model Python's anticipate.sweep uses.
  experiment::SweepSpec sweep;
  sweep.quick = vm.count("quick") > 0;
  sweep.seeds = vm["seeds"].as<int>();
  sweep.threads = vm["threads"].as<int>();
  sweep.configs = SplitList(vm["configs"].as<std::string>());
  sweep.planners = SplitList(vm["planners"].as<std::string>());
  sweep.backends = SplitList(vm["backends"].as<std::string>());
  sweep.rbf_centres = SplitInts("--rbf-centres", vm["rbf-centres"].as<std::string>(), 2, 64);
  sweep.chains = SplitInts("--chains", vm["chains"].as<std::string>(), 2, 1000);
  sweep.time_steps = SplitInts("--time-steps", vm["time-steps"].as<std::string>(), 10, 10000);
  sweep.set = ParseSettingList(vm, "set");
  sweep.grid = ParseSettingList(vm, "grid");
  if (vm.count("ablation")) sweep.ablation = SplitList(vm["ablation"].as<std::string>());
  if (vm.count("variant")) sweep.variant = vm["variant"].as<std::string>();
  sweep.family = vm.count("family") > 0;
  sweep.scenes = sweep.family ? Checked([&] {
    return experiment::FamilyInstances(vm["family"].as<std::string>(), vm["split"].as<std::string>(),
                                       vm["instances"].as<int>());
  })
                              : SplitList(vm["scenes"].as<std::string>());
  // A wall-time ratio means nothing across shards or ranks: only where one process
  // runs the whole sweep.
  sweep.thread_scaling = !use_mpi && shard_n == 1;
  sweep.scaling = !vm.count("no-scaling");
  if (vm.count("ablation") && sweep.ablation.empty()) throw po::error("--ablation: no modes");
  Checked([&] {  // the options alone, before any folder or scene (a typo costs nothing)
    experiment::SweepSpec bare = sweep;
    bare.scenes.clear();
    experiment::SceneCache none;
    return experiment::ExpandSweep(bare, none);
  });

  std::filesystem::path out_dir;
  if (vm.count("out")) {  // checked before any work: a bad folder must not cost a whole benchmark
    out_dir = vm["out"].as<std::string>();
    if (out_dir.empty()) throw po::error("--out must name a folder");
    if (std::filesystem::exists(out_dir) && !std::filesystem::is_directory(out_dir))
      throw po::error("--out '" + out_dir.string() + "' exists and is not a folder");
    if (lead) std::filesystem::create_directories(out_dir);
  }
  std::optional<OutputLock> lock;  // one sweep at a time into a folder: exit 5 for a second
  if (!out_dir.empty() && lead) lock.emplace(out_dir);  // under MPI, rank 0 writes and holds it

  Bench bench;
  bench.scenes().SetStopFlag(StopFlag());  // a family's route checks take seconds each
  // Loads (and checks) every scene first: a bad file or setting fails before any run.
  for (auto& group : Checked([&] { return experiment::ExpandSweep(sweep, bench.scenes(), ThrowIfStopped); }))
    bench.Add(group.specs, group.threads, group.label, group.alone);
  const bool family_mode = sweep.family;
  const int threads = sweep.threads;
  const bool thread_scaling = !family_mode && threads > 1 && !sweep.scenes.empty() && sweep.thread_scaling;
  bench.Seal();
  bench.Shard(shard_i, shard_n);

  // Only the lead touches files: the records so far (--resume), then the writer.
  std::unique_ptr<experiment::LineWriter> writer;
  if (lead) {
    if (shard_n > 1)
      std::cerr << "shard " << shard_i << "/" << shard_n << ": " << bench.Selected() << " of " << bench.size()
                << " runs\n";
    const std::filesystem::path runs = out_dir / "runs.jsonl";
    bool append = false;
    if (resume && std::filesystem::exists(runs)) {
      std::size_t unmatched = 0;
      const std::size_t kept = bench.Resume(runs, &unmatched);
      std::cerr << "resume: " << kept << " of " << bench.Selected() << " runs already in " << runs.string()
                << ", running " << bench.Selected() - kept << "\n";
      if (unmatched)
        std::cerr << "resume: " << unmatched << " records in " << runs.string()
                  << " are of no spec in this sweep (kept in the file, left out of the tables)\n";
      append = true;
    }
    if (!out_dir.empty()) writer = std::make_unique<experiment::LineWriter>(runs, append);
  }

  BatchRunner runner = [](const std::vector<experiment::RunSpec>& specs, int t, const experiment::RunFunction& run,
                          const experiment::RecordSink& sink) { experiment::ThreadExecutor(t).Run(specs, run, sink); };
#ifdef ANTICIPATE_HAVE_MPI
  std::unique_ptr<experiment::MpiSession> mpi;
  std::unique_ptr<experiment::MpiExecutor> executor;
  if (use_mpi) {
    mpi = std::make_unique<experiment::MpiSession>();
    try {
      executor = std::make_unique<experiment::MpiExecutor>(*mpi, threads);
    } catch (const std::invalid_argument& e) {
      throw po::error(std::string("--threads: ") + e.what());  // the same on every rank: each exits 2
    }
    if (mpi->rank() != 0) {
      // A failure here is the job's: one rank's error ends every rank.
      try {
        executor->Serve([&](const experiment::RunSpec& s) { return bench.RunOne(s); });
      } catch (const std::exception& e) {
        // A stop signal (mpirun forwards it to every rank) ends the job with its code.
        if (const int signal = StopSignal()) mpi->Abort(128 + signal);
        std::cerr << "anticipate bench (rank " << mpi->rank() << "): error: " << e.what() << "\n";
        mpi->Abort(1);
      }
      return 0;
    }
    runner = [&](const std::vector<experiment::RunSpec>& specs, int t, const experiment::RunFunction& run,
                 const experiment::RecordSink& sink) {
      if (t != threads) throw std::logic_error("MPI batches run with --threads threads per rank");
      executor->Run(specs, run, sink);
    };
    // One write: mpirun forwards each write of a rank on its own, so a line written
    // piece by piece can come out split around the table on stdout.
    std::cerr << ("mpi: " + std::to_string(mpi->size()) + " ranks x " + std::to_string(threads) + " thread(s)\n")
              << std::flush;
  }
#endif
  int code = 0;
  try {
    experiment::PrintHeader(std::cout);
    ProgressLine progress(!vm.count("quiet"));
    try {
      bench.Execute(runner, writer.get(), true, progress);
    } catch (const sim::Stopped&) {
      progress.Clear();
      // What finished is kept: each record was written (and flushed) as it came.
      if (writer)
        std::cerr << "anticipate bench: the runs finished before the stop are in " << (out_dir / "runs.jsonl").string()
                  << "; --resume runs the rest\n";
      throw;
    }
#ifdef ANTICIPATE_HAVE_MPI
    if (executor) executor->Finish();
#endif
    const auto records = bench.Records();
    if (thread_scaling) {
      const json scaling = experiment::AggregateJson(records)["scaling"];
      if (scaling.contains("threads"))
        std::cout << "thread scaling: " << FormatG(scaling["threads"]["speedup"].get<double>(), 3) << "x with "
                  << threads << " threads (" << std::thread::hardware_concurrency() << " hardware threads)\n";
    }
    std::vector<json> family_rows;
    if (family_mode) {
      family_rows = experiment::FamilyRows(records);
      std::cout << "\n";
      experiment::PrintFamilyReport(std::cout, family_rows);
    }
    const auto ablation_rows = experiment::AblationRows(records);
    if (!ablation_rows.empty()) {
      std::cout << "\n";
      experiment::PrintAblation(std::cout, ablation_rows);
    }
    if (!out_dir.empty()) {
      json all = experiment::AggregateJson(records);
      if (family_mode) all["families"] = family_rows;
      if (!ablation_rows.empty()) {
        all["ablation"] = ablation_rows;
        experiment::WriteFileAtomically(out_dir / "ablation.md", experiment::AblationMarkdown(ablation_rows));
      }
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
      code = 4;
    }
  } catch (const std::exception& e) {
#ifdef ANTICIPATE_HAVE_MPI
    if (mpi && mpi->size() > 1) {  // the other ranks wait for rank 0: end the job
      if (const int signal = StopSignal()) mpi->Abort(128 + signal);
      std::cerr << "anticipate bench: error: " << e.what() << "\n";
      mpi->Abort(1);
    }
#endif
    throw;
  }
  return code;
}

int RunAggregate(const std::vector<std::string>& args) {
  po::options_description options("options");
  options.add_options()("help,h", "show this help")(
      "records", po::value<std::vector<std::string>>(), "JSON-lines files of run records (runs.jsonl, shards)")(
      "out", po::value<std::string>(), "write bench.json and bench.csv (and families.md) into this folder")(
      "quiet,q", "no progress line on stderr (there is none unless stderr is a terminal)");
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
  // The tables replace DIR's: one writer at a time, as for bench (exit 5 for a second).
  std::optional<OutputLock> lock;
  if (vm.count("out")) lock.emplace(vm["out"].as<std::string>());
  std::vector<experiment::RunRecord> records;
  // A run is its spec: the same run twice (a shard given twice, a rerun, or a mode
  // that two sweeps both ran, at another index) counts once; two different records
  // for it mean files of different sweeps or builds. The index, the spec's position
  // in its sweep, is left out of the key and of the comparison.
  std::map<std::string, std::pair<std::string, std::string>> seen;  // spec -> file, layout-free text
  const auto placeless = [](const experiment::RunRecord& r) {
    experiment::RunRecord copy = r;
    copy.index = -1;
    return experiment::LayoutFreeText(copy);
  };
  int duplicates = 0;
  const auto& files = vm["records"].as<std::vector<std::string>>();
  ProgressLine progress(!vm.count("quiet"));
  const double started = experiment::SteadySeconds();
  for (std::size_t f = 0; f < files.size(); ++f) {
    const std::string& path = files[f];
    if (progress.enabled() && f > 0) {
      const double elapsed = experiment::SteadySeconds() - started;
      progress.Show("reading " + std::to_string(f + 1) + "/" + std::to_string(files.size()) + " files, " +
                    std::to_string(records.size()) + " records, about " +
                    DurationText(elapsed / static_cast<double>(f) * static_cast<double>(files.size() - f)) + " left");
    }
    int torn = 0;
    auto part = experiment::ReadRecords(path, &torn);
    if (torn) {
      progress.Clear();
      std::cerr << path << ": skipped a torn last line (a run that was cut off)\n";
    }
    // Empty tables from an empty file would look like a sweep with no runs.
    if (part.empty() && !torn) throw po::error(path + ": holds no run records (it is empty or blank)");
    for (auto& r : part) {
      const auto [it, fresh] = seen.try_emplace(experiment::SpecKey(r.spec), path, placeless(r));
      if (!fresh) {
        if (it->second.second != placeless(r))
          throw po::error(path + ": run " + std::to_string(r.index) + " (" + r.spec.scene + ", seed " +
                          std::to_string(r.spec.seed) + ") differs from its record in " + it->second.first +
                          " (shards of different sweeps or builds?)");
        ++duplicates;
        continue;
      }
      records.push_back(std::move(r));
    }
  }
  progress.Clear();
  if (duplicates) std::cerr << "aggregate: left out " << duplicates << " duplicate records (the same run in two files)\n";
  experiment::PrintHeader(std::cout);
  const json all = experiment::AggregateJson(records);
  for (const auto& row : all["rows"]) experiment::PrintRow(std::cout, row);
  const auto family_rows = experiment::FamilyRows(records);
  if (!family_rows.empty()) {
    std::cout << "\n";
    experiment::PrintFamilyReport(std::cout, family_rows);
  }
  const auto ablation_rows = experiment::AblationRows(records);
  if (!ablation_rows.empty()) {
    std::cout << "\n";
    experiment::PrintAblation(std::cout, ablation_rows);
  }
  if (vm.count("out")) {
    const std::filesystem::path dir = vm["out"].as<std::string>();
    std::filesystem::create_directories(dir);
    json out = all;
    if (!family_rows.empty()) out["families"] = family_rows;
    if (!ablation_rows.empty()) {
      out["ablation"] = ablation_rows;
      experiment::WriteFileAtomically(dir / "ablation.md", experiment::AblationMarkdown(ablation_rows));
    }
    experiment::WriteFileAtomically(dir / "bench.json", out.dump(2) + "\n");
    experiment::WriteFileAtomically(dir / "bench.csv", experiment::CsvText(all["rows"]));
    if (!family_rows.empty()) experiment::WriteFileAtomically(dir / "families.md", experiment::FamilyMarkdown(family_rows));
  }
  const auto failures = experiment::FailureLines(records);
  for (const auto& f : failures) std::cerr << "failed: " << f << "\n";
  return failures.empty() ? 0 : 4;
}

}  // namespace anticipate::app
