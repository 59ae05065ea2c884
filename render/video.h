#pragma once
// A video from a frame sequence, through the ffmpeg program where it is installed,
// and the one way this project runs an external program (ffmpeg, gnuplot): in its
// own process group, stoppable, and never outliving the caller.
#include <functional>
#include <string>
#include <vector>

namespace anticipate::render {

// True if an executable named `program` is in a folder of PATH.
bool ProgramOnPath(const std::string& program);
inline bool FfmpegAvailable() { return ProgramOnPath("ffmpeg"); }

struct ProgramRun {
  bool started = false;   // false: not on PATH, or fork failed (see `error`)
  bool stopped = false;   // ended because `stop` returned true
  int exit_code = -1;     // when it exited
  int signal = 0;         // when a signal ended it
  std::string error;      // why it did not start
  bool Succeeded() const { return started && !stopped && signal == 0 && exit_code == 0; }
};

// Runs argv[0], looked up on PATH, with `argv`, in folder `cwd` (the caller's if
// empty), stdin from /dev/null, stdout and stderr appended to `log_path`. The child
// runs in a process group of its own, so a terminal's Ctrl-C reaches only this
// process, which decides: every 10 ms `stop` (if set) is asked, and when it returns
// true the group gets SIGTERM (SIGKILL 2 s later) and is waited for. The child also
// gets SIGKILL when the caller dies (PR_SET_PDEATHSIG), so no child is left behind.
// Call from the thread that lives as long as the process (the main thread).
ProgramRun RunProgram(const std::vector<std::string>& argv, const std::string& cwd, const std::string& log_path,
                      const std::function<bool()>& stop = {});

enum class VideoResult { kWritten, kNoFfmpeg, kStopped };

// Encodes frames_dir/000000.png ... at `fps` into `output` (H.264, yuv420p, through
// output.tmp + rename). kNoFfmpeg (`message` says so) when ffmpeg is not installed;
// kStopped (no output, no temporary) when `stop` returned true; throws
// std::runtime_error with ffmpeg's own message when it fails or is killed.
VideoResult EncodeVideo(const std::string& frames_dir, double fps, const std::string& output, std::string& message,
                        const std::function<bool()>& stop = {});

}  // namespace anticipate::render
