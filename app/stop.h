#pragma once
// Stopping a command on SIGINT/SIGTERM without losing anything: the handlers only
// record the signal (an atomic store, nothing else, so nothing async-unsafe runs in
// them); the loops that take time (learning iterations, trials, frames, the ffmpeg
// and gnuplot children) poll StopSignal() and unwind with Interrupted, so that every
// destructor runs (the staging folder is removed, the lock released) and main()
// exits 128 + signal (130 for SIGINT, 143 for SIGTERM).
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
// code that says "stopped"). Each is one-shot (SA_RESETHAND): a second Ctrl-C ends
// the process at once; the target folder is intact then (only the staging folder
// beside it is left, and the next run into it removes it). Also ignores SIGXFSZ, so
// that a file-size limit is a write error, not a kill.
void InstallStopHandlers();

// The first stop signal received since InstallStopHandlers(), or 0.
int StopSignal();
// Throws Interrupted if a stop signal was received.
void ThrowIfStopped();

}  // namespace anticipate::app
