#pragma once
// Stopping a command on SIGINT/SIGTERM without losing anything: the handlers only
// record the signal (atomic stores and one write(2) of a prepared message, nothing
// async-unsafe); the loops that take time poll it and unwind, so that every
// destructor runs (the staging folder is removed, the lock released) and main()
// exits 128 + signal (130 for SIGINT, 143 for SIGTERM). The learner polls StopFlag()
// at every control step (sim::Rollout throws sim::Stopped); frames, the ffmpeg and
// gnuplot children and the sweeps poll StopSignal() and throw Interrupted.
// docs/outputs.md states the guarantee.
#include <atomic>
#include <stdexcept>

namespace anticipate::app {

// Thrown where a loop sees a stop request. main() turns it into exit 128 + signal().
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal);
  int signal() const { return signal_; }

 private:
  int signal_;
};

// Installs the SIGINT and SIGTERM handlers (for the rest of the process: a signal
// after the command's work, when its outputs are in place, must not kill it with a
// code that says "stopped"). The first signal is acknowledged on stderr at once.
// Not one-shot: `timeout` and a terminal's Ctrl-C signal the whole process group, so
// a second signal often follows the first at once, and it must not kill the process
// before the lock and the staging folder are gone; it is acknowledged too and
// otherwise changes nothing. Also ignores SIGXFSZ, so that a file-size limit is a
// write error, not a kill.
void InstallStopHandlers();

// The first stop signal received since InstallStopHandlers(), or 0.
int StopSignal();
// True once a stop signal was received: the token the learner and the executors poll
// (experiment::ExecuteOptions::stop).
const std::atomic<bool>* StopFlag();
// Throws Interrupted if a stop signal was received.
void ThrowIfStopped();

// Blocks SIGINT and SIGTERM in the calling thread, and so in the threads it starts
// from then on: for the process's last moments, when the work is done and cleaned up
// and nothing is left to stop. A late signal (the second of `timeout`'s or a
// terminal's pair) then stays pending instead of breaking exit-time work: LeakSanitizer's
// leak check stops every thread through a tracer thread of its own, and a stop signal
// arriving during it left the process hung (measured on the ASan build: a double
// SIGINT 10 ms apart, 2/2 hung with detect_leaks=1, 0/2 without).
void HoldStopSignals();

}  // namespace anticipate::app
