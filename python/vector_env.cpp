#include "python/vector_env.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace anticipate::python {

namespace {
// Spins of a waiting thread before it sleeps: about 50 microseconds here.
constexpr int kSpins = 20000;

template <class Ready>
bool SpinUntil(const Ready& ready) {
  for (int k = 0; k < kSpins; ++k) {
    if (ready()) return true;
    if (k % 64 == 63) std::this_thread::yield();
  }
  return ready();
}
}  // namespace

WorkerPool::WorkerPool(int threads) : threads_(threads) {
  if (threads < 1 || threads > 256)
    throw std::invalid_argument("VectorEnv: threads must be 1..256, got " + std::to_string(threads));
  for (int k = 1; k < threads_; ++k) workers_.emplace_back([this] { Work(); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (auto& t : workers_) t.join();
}

void WorkerPool::RunClaimed() {
  for (int i = next_.fetch_add(1); i < count_; i = next_.fetch_add(1)) {
    try {
      (*job_)(i);
    } catch (...) {
      errors_[i] = std::current_exception();  // one slot per index: no race
    }
  }
}

void WorkerPool::Work() {
  std::uint64_t seen = 0;
  for (;;) {
    const auto started = [&] { return stop_.load() || generation_.load() != seen; };
    if (!SpinUntil(started)) {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, started);
    }
    if (stop_) return;
    seen = generation_.load();
    RunClaimed();
    if (pending_.fetch_sub(1) == 1) {
      std::lock_guard<std::mutex> lock(mutex_);  // the caller may be about to sleep on done_
      done_.notify_one();
    }
  }
}

void WorkerPool::Run(int count, const std::function<void(int)>& job) {
  errors_.assign(count, nullptr);
  job_ = &job;
  count_ = count;
  next_ = 0;
  const bool parallel = threads_ > 1 && count > 1;
  if (parallel) {
    pending_ = threads_ - 1;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      generation_.fetch_add(1);  // publishes job_, count_ and next_ to the workers
    }
    start_.notify_all();
  }
  RunClaimed();
  if (parallel) {
    const auto finished = [&] { return pending_.load() == 0; };
    if (!SpinUntil(finished)) {
      std::unique_lock<std::mutex> lock(mutex_);
      done_.wait(lock, finished);
    }
  }
  for (const auto& e : errors_)
    if (e) std::rethrow_exception(e);
}

VectorEnv::VectorEnv(std::shared_ptr<const scenes::Scene> scene, const EnvOptions& options, int count, int threads,
                     AutoresetMode mode)
    : mode_(mode), pool_(std::max(1, std::min(threads, std::max(count, 1)))) {
  if (count < 1 || count > 65536) throw std::invalid_argument("VectorEnv: num_envs must be 1..65536, got " + std::to_string(count));
  if (threads < 1 || threads > 256) throw std::invalid_argument("VectorEnv: threads must be 1..256, got " + std::to_string(threads));
  for (int i = 0; i < count; ++i) {
    EnvOptions o = options;
    o.seed = options.seed + static_cast<std::uint64_t>(i);
    envs_.push_back(std::make_unique<Env>(scene, o));
  }
  ended_.assign(count, 0);
  started_.assign(count, 0);
}

void VectorEnv::Resize(VectorStep& out) const {
  const int n = count();
  const int dim = envs_.front()->scene().automaton.StateDimension();
  out.x.resize(n, dim);
  out.location.assign(n, -1);
  out.reward.assign(n, 0.0);
  out.time.assign(n, 0.0);
  out.terminated.assign(n, 0);
  out.truncated.assign(n, 0);
  out.success.assign(n, 0);
  out.left_invariant.assign(n, 0);
  out.held.assign(n, 0);
  out.autoreset.assign(n, 0);
  out.transition.assign(n, -1);
  if (mode_ == AutoresetMode::kSameStep) {
    out.final_x.setZero(n, dim);
    out.final_location.assign(n, -1);
    out.final_mask.assign(n, 0);
  } else {
    out.final_x.resize(0, dim);
    out.final_location.clear();
    out.final_mask.clear();
  }
}

void VectorEnv::Observe(int i, VectorStep& out) const {
  out.x.row(i) = envs_[i]->State().transpose();
  out.location[i] = envs_[i]->Location();
  out.time[i] = envs_[i]->episode_steps() * envs_[i]->time_step();
}

void VectorEnv::Reset(std::optional<std::uint64_t> seed, const std::vector<std::uint8_t>* mask, VectorStep& out) {
  if (mask && static_cast<int>(mask->size()) != count())
    throw std::invalid_argument("reset: reset_mask must have " + std::to_string(count()) + " entries, got " +
                                std::to_string(mask->size()));
  Resize(out);
  pool_.Run(count(), [&](int i) {
    if (!mask || (*mask)[i]) {
      std::optional<std::uint64_t> s;
      if (seed) s = *seed + static_cast<std::uint64_t>(i);
      envs_[i]->Reset(s, std::nullopt, std::nullopt);
      ended_[i] = 0;
      started_[i] = 1;
    }
    Observe(i, out);
  });
}

void VectorEnv::Step(const double* actions, VectorStep& out) {
  const int dim = envs_.front()->ActionDimension();
  for (int i = 0; i < count(); ++i) {
    if (!started_[i]) throw std::logic_error("step() before reset(): call reset() first");
    if (mode_ == AutoresetMode::kDisabled && ended_[i])
      throw std::logic_error("step: environment " + std::to_string(i) +
                             "'s episode ended and autoreset_mode is DISABLED: reset it (reset(options={'reset_mask': ...}))");
    for (int k = 0; k < dim; ++k)
      if (!std::isfinite(actions[i * dim + k]))
        throw std::invalid_argument("step: actions[" + std::to_string(i) + ", " + std::to_string(k) + "] is not finite (" +
                                    std::to_string(actions[i * dim + k]) + ")");
  }
  Resize(out);
  pool_.Run(count(), [&](int i) {
    Env& env = *envs_[i];
    if (mode_ == AutoresetMode::kNextStep && ended_[i]) {
      // Gymnasium's next-step autoreset: this step ignores the action and starts the
      // next episode (the stream goes on): its first observation, reward 0, both flags false.
      env.Reset(std::nullopt, std::nullopt, std::nullopt);
      ended_[i] = 0;
      out.autoreset[i] = 1;
      Observe(i, out);
      return;
    }
    const sim::Vector a = Eigen::Map<const sim::Vector>(actions + static_cast<std::ptrdiff_t>(i) * dim, dim);
    const StepResult r = env.Step(a);
    out.reward[i] = r.reward;
    out.terminated[i] = r.terminated;
    out.truncated[i] = r.truncated;
    out.success[i] = r.success;
    out.left_invariant[i] = r.left_invariant;
    out.held[i] = r.held;
    out.transition[i] = r.transition;
    const bool ended = r.terminated || r.truncated;
    if (mode_ == AutoresetMode::kSameStep && ended) {
      out.final_x.row(i) = r.x.transpose();
      out.final_location[i] = r.location;
      out.final_mask[i] = 1;
      out.time[i] = env.episode_steps() * env.time_step();
      const double t = out.time[i];
      env.Reset(std::nullopt, std::nullopt, std::nullopt);
      out.x.row(i) = env.State().transpose();
      out.location[i] = env.Location();
      out.time[i] = t;  // info["time"]: the ended episode's (as final_info)
      return;
    }
    ended_[i] = ended;
    out.x.row(i) = r.x.transpose();
    out.location[i] = r.location;
    out.time[i] = env.episode_steps() * env.time_step();
  });
}

}  // namespace anticipate::python
