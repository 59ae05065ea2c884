#include "experiment/executor.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "sim/simulator.h"

namespace anticipate::experiment {

double SteadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

namespace {
double PeakRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // ru_maxrss is in KiB on Linux
}
}  // namespace

namespace {
int EnvCount(const char* name) {
  const char* text = std::getenv(name);
  if (!text || !*text) return -1;
  char* end = nullptr;
  const long n = std::strtol(text, &end, 10);
  return *end == '\0' && n >= 0 && n < 1000000 ? static_cast<int>(n) : -1;
}
}  // namespace

int MpirunSize() { return std::max(EnvCount("OMPI_COMM_WORLD_SIZE"), 0); }
int MpirunRank() { return std::max(EnvCount("OMPI_COMM_WORLD_RANK"), 0); }

std::string HostName() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

RunRecord RunGuarded(const RunFunction& run, const RunSpec& spec, int index, int worker, double sweep_start) {
  const double start = SteadySeconds();
  RunRecord record;
  try {
    record = run(spec);
  } catch (const sim::Stopped&) {
    throw;  // a stop request is the sweep's, not this run's failure
  } catch (const std::exception& e) {
    record = RunRecord{};
    record.status = "error";
    record.error = e.what();
  } catch (...) {
    record = RunRecord{};
    record.status = "error";
    record.error = "unknown exception";
  }
  const double end = SteadySeconds();
  record.index = index;
  record.spec = spec;
  if (record.failed()) {
    record.solved = false;
    record.wall_seconds = end - start;
  }
  record.started = start - sweep_start;
  record.finished = end - sweep_start;
  record.peak_rss_mb = PeakRssMb();
  record.worker = worker;
  static const std::string host = HostName();
  record.host = host;
  return record;
}

ThreadExecutor::ThreadExecutor(int threads) : threads_(threads) {
  if (threads < 1 || threads > 256)
    throw std::invalid_argument("threads must be in 1..256, got " + std::to_string(threads));
}

SweepResult ThreadExecutor::Run(const std::vector<RunSpec>& specs, const RunFunction& run, const RecordSink& sink) {
  SweepResult result;
  result.records.resize(specs.size());
  const int n = static_cast<int>(specs.size());
  const double sweep_start = SteadySeconds();
  std::atomic<int> next{0};
  std::mutex mutex;
  std::vector<bool> done(specs.size(), false);
  int emitted = 0;  // records before this index have reached the sink
  std::exception_ptr sink_error, stopped;
  auto work = [&](int worker) {
    for (int i; (i = next++) < n;) {
      RunRecord record;
      try {
        record = RunGuarded(run, specs[i], i, worker, sweep_start);
      } catch (const sim::Stopped&) {
        // No new runs; the ones in flight see the same request within a step. The
        // records before this one still reach the sink.
        std::lock_guard<std::mutex> lock(mutex);
        if (!stopped) stopped = std::current_exception();
        next = n;
        return;
      }
      std::lock_guard<std::mutex> lock(mutex);
      result.records[i] = std::move(record);
      done[i] = true;
      // Hand on every record whose predecessors are all done, in spec order.
      while (emitted < n && done[emitted]) {
        if (sink && !sink_error) {
          try {
            sink(result.records[emitted]);
          } catch (...) {
            sink_error = std::current_exception();  // e.g. the disk is full: stop after the runs in flight
            next = n;
          }
        }
        ++emitted;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(threads_, std::max(n, 1)); ++t) pool.emplace_back(work, t);
  work(0);
  for (auto& t : pool) t.join();
  if (sink_error) std::rethrow_exception(sink_error);
  if (stopped) std::rethrow_exception(stopped);
  result.wall_seconds = SteadySeconds() - sweep_start;
  for (const auto& r : result.records) result.failed += r.failed() ? 1 : 0;
  return result;
}

}  // namespace anticipate::experiment
