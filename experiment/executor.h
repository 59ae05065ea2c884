#pragma once
// Runs a sweep's specs and collects their records. Every run is wrapped: one that
// throws becomes a record with status "error" and its message, and the sweep goes
// on, except for sim::Stopped (a stop request): no further run starts, the records
// before the stopped one reach the sink, and Run rethrows it. Records reach the sink
// in spec order whatever finished first, so the JSON lines of a sweep do not depend
// on the thread count.
#include <functional>
#include <string>
#include <vector>

#include "experiment/record.h"

namespace anticipate::experiment {

// Runs one spec. Must be safe to call from several threads at once for threads > 1
// (each call builds its own plant and learner; scenes are shared read-only).
using RunFunction = std::function<RunRecord(const RunSpec&)>;
// Receives each record once, in spec order, from one thread at a time.
using RecordSink = std::function<void(const RunRecord&)>;

struct SweepResult {
  std::vector<RunRecord> records;  // in spec order
  int failed = 0;                  // records with status "error"
  double wall_seconds = 0;         // of the whole sweep
};

class Executor {
 public:
  virtual ~Executor() = default;
  virtual SweepResult Run(const std::vector<RunSpec>& specs, const RunFunction& run, const RecordSink& sink = {}) = 0;
};

// threads = 1 runs on the calling thread; more run specs on a pool, the next free
// thread taking the next spec.
class ThreadExecutor final : public Executor {
 public:
  explicit ThreadExecutor(int threads);  // 1..256, else std::invalid_argument
  SweepResult Run(const std::vector<RunSpec>& specs, const RunFunction& run, const RecordSink& sink = {}) override;

 private:
  int threads_;
};

// Calls `run` and throws only sim::Stopped: any other exception becomes an error record. Fills the
// index, the spec and the layout fields (times relative to `sweep_start_seconds`,
// a steady-clock reading in seconds; peak memory; `worker`; the host). `rank` is
// left 0 for the MPI executor to set.
RunRecord RunGuarded(const RunFunction& run, const RunSpec& spec, int index, int worker, double sweep_start_seconds);

// The size of the Open MPI job this process was started in (mpirun, or srun with
// Open MPI's PMIx), from OMPI_COMM_WORLD_SIZE; 0 when not started by one. Needs no
// MPI library, so that a build without MPI can refuse to run N copies of a sweep.
int MpirunSize();
// This process's rank in that job, from OMPI_COMM_WORLD_RANK; 0 when not started by one.
int MpirunRank();

// This machine's host name ("unknown" when it cannot be read).
std::string HostName();

// Seconds on the steady clock (for sweep_start_seconds).
double SteadySeconds();

}  // namespace anticipate::experiment
