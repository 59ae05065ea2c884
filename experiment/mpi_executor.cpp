#include "experiment/mpi_executor.h"

#include <mpi.h>

#include <chrono>
#include <climits>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "sim/simulator.h"

namespace anticipate::experiment {
namespace {

using nlohmann::json;

// Point-to-point protocol inside a batch. A worker thread sends kTagResult with its
// last record's JSON (empty on its first request) and waits for kTagIndex: the next
// spec index, or -1 when the batch has nothing left for it.
constexpr int kTagResult = 1;
constexpr int kTagIndex = 2;

void BroadcastText(std::string& text) {
  long long n = static_cast<long long>(text.size());
  MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  if (n > INT_MAX) throw std::runtime_error("MPI executor: a batch of specs over 2 GB");
  text.resize(static_cast<std::size_t>(n));
  MPI_Bcast(text.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
}

}  // namespace

MpiSession::MpiSession() {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (initialized) throw std::logic_error("MpiSession: MPI is already initialised");
  int provided = MPI_THREAD_SINGLE;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
  threads_ok_ = provided >= MPI_THREAD_SERIALIZED;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

void MpiSession::Abort(int code) {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);  // MPI_Abort does not return; this is for the compiler
}

MpiExecutor::MpiExecutor(MpiSession& session, int threads) : session_(session), threads_(threads) {
  if (threads < 1 || threads > 256)
    throw std::invalid_argument("threads must be in 1..256, got " + std::to_string(threads));
  if (threads > 1 && !session.threads_ok())
    throw std::invalid_argument("threads > 1 under MPI need MPI_THREAD_SERIALIZED, which this MPI does not provide");
}

SweepResult MpiExecutor::Run(const std::vector<RunSpec>& specs, const RunFunction& run, const RecordSink& sink) {
  if (session_.rank() != 0) throw std::logic_error("MpiExecutor::Run is for rank 0; other ranks Serve()");
  const int n = static_cast<int>(specs.size());
  const int ranks = session_.size();
  if (ranks > 1) {
    int header[2] = {n, threads_};
    MPI_Bcast(header, 2, MPI_INT, 0, MPI_COMM_WORLD);
    json list = json::array();
    for (const auto& s : specs) list.push_back(ToJson(s));
    std::string text = list.dump();
    BroadcastText(text);
  }
  SweepResult result;
  result.records.resize(specs.size());
  const double sweep_start = SteadySeconds();
  std::mutex mutex;  // guards everything below
  int next = 0;
  bool stop = false;
  std::vector<bool> done(specs.size(), false);
  int emitted = 0;
  std::exception_ptr error;
  // Under the lock.
  const auto take = [&]() { return stop || next >= n ? -1 : next++; };
  const auto store = [&](RunRecord&& record) {
    const int i = record.index;
    if (i < 0 || i >= n || done[i]) throw std::runtime_error("MPI executor: a record for a spec index it did not hand out");
    result.records[i] = std::move(record);
    done[i] = true;
    while (emitted < n && done[emitted]) {  // spec order, as ThreadExecutor
      if (sink && !error) {
        try {
          sink(result.records[emitted]);
        } catch (...) {
          error = std::current_exception();  // e.g. the disk is full: stop after the runs in flight
          stop = true;
        }
      }
      ++emitted;
    }
  };
  const auto local = [&](int worker) {
    for (;;) {
      int i;
      {
        std::lock_guard<std::mutex> lock(mutex);
        i = take();
      }
      if (i < 0) return;
      RunRecord record;
      try {
        record = RunGuarded(run, specs[i], i, worker, sweep_start);
      } catch (const sim::Stopped&) {
        // A stop request: no more runs here; the caller ends the job (the other ranks
        // see the request too).
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        stop = true;
        return;
      }
      std::lock_guard<std::mutex> lock(mutex);
      store(std::move(record));
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads_; ++t) pool.emplace_back(local, t);
  // This thread only talks to the other ranks; it polls (and sleeps between polls)
  // because a blocking MPI receive spins and would take a core from the runs.
  int remote = (ranks - 1) * threads_;  // worker threads that have not yet been told "no more"
  while (remote > 0) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &flag, &status);
    if (!flag) {
      std::this_thread::sleep_for(std::chrono::microseconds(100));
      continue;
    }
    int count = 0;
    MPI_Get_count(&status, MPI_CHAR, &count);
    std::string payload(static_cast<std::size_t>(count), '\0');
    MPI_Recv(payload.data(), count, MPI_CHAR, status.MPI_SOURCE, kTagResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    int reply = -1;
    {
      std::lock_guard<std::mutex> lock(mutex);
      try {
        if (!payload.empty()) store(RunRecordFromJson(json::parse(payload)));
      } catch (...) {
        if (!error) error = std::current_exception();
        stop = true;
      }
      reply = take();
    }
    MPI_Send(&reply, 1, MPI_INT, status.MPI_SOURCE, kTagIndex, MPI_COMM_WORLD);
    if (reply < 0) --remote;
  }
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  result.wall_seconds = SteadySeconds() - sweep_start;
  for (const auto& r : result.records) result.failed += r.failed() ? 1 : 0;
  return result;
}

void MpiExecutor::Serve(const RunFunction& run) {
  if (session_.rank() == 0) throw std::logic_error("MpiExecutor::Serve is for ranks > 0");
  for (;;) {
    int header[2] = {0, 0};
    MPI_Bcast(header, 2, MPI_INT, 0, MPI_COMM_WORLD);
    if (header[0] < 0) return;  // Finish()
    const int threads = header[1];
    std::string text;
    BroadcastText(text);
    std::vector<RunSpec> specs;
    for (const auto& s : json::parse(text)) specs.push_back(RunSpecFromJson(s));
    const double sweep_start = SteadySeconds();
    std::mutex mpi;  // MPI_THREAD_SERIALIZED: one thread in MPI at a time
    std::exception_ptr stopped;  // a stop request seen by a worker: rethrown once all are joined
    const auto work = [&](int worker) {
      std::string payload;  // the previous record, sent with the request for the next index
      for (;;) {
        int index = -1;
        {
          std::lock_guard<std::mutex> lock(mpi);
          MPI_Send(payload.data(), static_cast<int>(payload.size()), MPI_CHAR, 0, kTagResult, MPI_COMM_WORLD);
          MPI_Recv(&index, 1, MPI_INT, 0, kTagIndex, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        }
        if (index < 0 || index >= static_cast<int>(specs.size())) return;
        RunRecord record;
        try {
          record = RunGuarded(run, specs[index], index, worker, sweep_start);
        } catch (const sim::Stopped&) {
          std::lock_guard<std::mutex> lock(mpi);
          if (!stopped) stopped = std::current_exception();
          return;
        }
        record.rank = session_.rank();
        payload = ToJson(record).dump();
      }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(work, t);
    work(0);
    for (auto& t : pool) t.join();
    if (stopped) std::rethrow_exception(stopped);
  }
}

void MpiExecutor::Finish() {
  if (session_.rank() != 0 || session_.size() < 2) return;
  int header[2] = {-1, 0};
  MPI_Bcast(header, 2, MPI_INT, 0, MPI_COMM_WORLD);
}

}  // namespace anticipate::experiment
