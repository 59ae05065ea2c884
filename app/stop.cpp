#include "app/stop.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <string>
#include <type_traits>

namespace anticipate::app {
namespace {

// Lock-free, hence safe to store from a signal handler.
std::atomic<int> g_stop_signal{0};
std::atomic<bool> g_stop_requested{false};
std::atomic<int> g_signals{0};
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<bool>::is_always_lock_free);

// Prepared before the handlers are installed and never changed after: the handler
// only reads them. Plain arrays, not strings: a signal that reaches another thread
// (OpenBLAS's) while exit handlers run must not read a destroyed string.
struct Acknowledgement {
  char text[128];
  std::size_t size;
};
Acknowledgement g_ack_int{}, g_ack_term{}, g_ack_again{};
static_assert(std::is_trivially_destructible_v<Acknowledgement>);

void Prepare(Acknowledgement& ack, const std::string& text) {
  ack.size = std::min(text.size(), sizeof ack.text);
  std::memcpy(ack.text, text.data(), ack.size);
}

extern "C" void RecordStopSignal(int signal) {
  const int saved_errno = errno;
  int none = 0;
  g_stop_signal.compare_exchange_strong(none, signal);
  g_stop_requested.store(true);
  const Acknowledgement& ack =
      g_signals.fetch_add(1) > 0 ? g_ack_again : signal == SIGTERM ? g_ack_term : g_ack_int;
  // The acknowledgement: stderr only, so that stdout stays the command's output.
  [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, ack.text, ack.size);
  errno = saved_errno;
}

}  // namespace

Interrupted::Interrupted(int signal)
    : std::runtime_error(std::string("stopped by ") + (signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : "a signal")),
      signal_(signal) {}

void InstallStopHandlers() {
  if (g_ack_int.size == 0) {
    // On a terminal a progress line may be showing: clear it first.
    const std::string start = ::isatty(STDERR_FILENO) ? "\r\033[K" : "";
    const std::string rest = ": stopping (the earlier outputs are left as they were) ...\n";
    Prepare(g_ack_int, start + "anticipate: SIGINT" + rest);
    Prepare(g_ack_term, start + "anticipate: SIGTERM" + rest);
    Prepare(g_ack_again, start + "anticipate: already stopping, cleaning up ...\n");
  }
  struct sigaction action;
  std::memset(&action, 0, sizeof action);
  action.sa_handler = RecordStopSignal;
  sigemptyset(&action.sa_mask);
  // Both signals blocked while either handler runs: one acknowledgement at a time.
  sigaddset(&action.sa_mask, SIGINT);
  sigaddset(&action.sa_mask, SIGTERM);
  // SA_RESTART: a write or a wait in progress (libpng, streams) goes on rather than
  // failing with EINTR; the loops see the flag soon after. No SA_RESETHAND: see stop.h.
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  struct sigaction ignore;
  std::memset(&ignore, 0, sizeof ignore);
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGXFSZ, &ignore, nullptr);
}

int StopSignal() { return g_stop_signal.load(); }

const std::atomic<bool>* StopFlag() { return &g_stop_requested; }

void HoldStopSignals() {
  sigset_t stop;
  sigemptyset(&stop);
  sigaddset(&stop, SIGINT);
  sigaddset(&stop, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop, nullptr);
}

void ThrowIfStopped() {
  if (const int signal = g_stop_signal.load()) throw Interrupted(signal);
}

}  // namespace anticipate::app
