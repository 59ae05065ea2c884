#pragma once
// N environments (python/env.h) stepped together on a small thread pool: the C++ core
// of anticipate.VectorEnv (Gymnasium's vector API). Plain C++ so the binding can step
// with the GIL released. Each environment owns its plant and its start stream, so a
// step's result does not depend on which thread ran it: bit-identical for any thread count.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "python/env.h"

namespace anticipate::python {

// Gymnasium's gymnasium.vector.AutoresetMode.
enum class AutoresetMode { kNextStep, kSameStep, kDisabled };

// A fixed set of worker threads running one job over indices 0..count-1. Indices are
// claimed one at a time from a shared counter (an environment that resets costs more
// than one that steps), and a waiting thread spins briefly before it sleeps: a step of
// a few environments takes tens of microseconds, about what a condition variable's
// wake-up costs. threads == 1: no workers, the caller runs it.
class WorkerPool {
 public:
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  // Runs job(i) for every i; returns when all are done. Exceptions are kept per index
  // and the lowest index's is rethrown (the same one for any thread count).
  void Run(int count, const std::function<void(int)>& job);
  int threads() const { return threads_; }

 private:
  void Work();
  void RunClaimed();  // job(i) for every index this thread claims
  int threads_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int)>* job_ = nullptr;
  int count_ = 0;
  std::atomic<int> next_{0};      // the next unclaimed index
  std::atomic<int> pending_{0};   // workers still on this job
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<bool> stop_{false};
  std::vector<std::exception_ptr> errors_;
};

// The batch results of one step (or reset), row i for environment i.
struct VectorStep {
  sim::Matrix x;                // N x n
  std::vector<std::int64_t> location;
  std::vector<double> reward, time;
  std::vector<std::uint8_t> terminated, truncated, success, left_invariant, held, autoreset;
  std::vector<std::int64_t> transition;
  // kSameStep: the ended episode's last observation where it ended (final_mask).
  sim::Matrix final_x;
  std::vector<std::int64_t> final_location;
  std::vector<std::uint8_t> final_mask;
};

class VectorEnv {
 public:
  // `count` environments of `options` (options.seed + i seeds environment i's stream
  // until the first reset). threads: 1..256 (1: the calling thread alone).
  VectorEnv(std::shared_ptr<const scenes::Scene> scene, const EnvOptions& options, int count, int threads,
            AutoresetMode mode);

  // Resets the environments where mask is set (all without a mask); a seed gives
  // environment i seed + i (Gymnasium's convention). Fills `out` for every row.
  void Reset(std::optional<std::uint64_t> seed, const std::vector<std::uint8_t>* mask, VectorStep& out);
  // actions: N x ActionDimension(), row-major. Checks every row before stepping any
  // (std::invalid_argument naming the row), then steps all on the pool.
  void Step(const double* actions, VectorStep& out);

  int count() const { return static_cast<int>(envs_.size()); }
  int threads() const { return pool_.threads(); }
  AutoresetMode mode() const { return mode_; }
  Env& env(int i) { return *envs_[i]; }
  const Env& env(int i) const { return *envs_[i]; }

 private:
  void Resize(VectorStep& out) const;
  void Observe(int i, VectorStep& out) const;
  std::vector<std::unique_ptr<Env>> envs_;
  std::vector<std::uint8_t> ended_;  // the episode ended at the last step (NEXT_STEP: reset at the next)
  std::vector<std::uint8_t> started_;
  AutoresetMode mode_;
  WorkerPool pool_;
};

}  // namespace anticipate::python
