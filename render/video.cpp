#include "render/video.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/statvfs.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace anticipate::render {
namespace {

std::string FindProgram(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const std::string candidate = (std::filesystem::path(dir) / program).string();
    std::error_code error;
    if (std::filesystem::is_regular_file(candidate, error) && ::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

// The last `lines` lines of a log, for an error message.
std::string Tail(const std::string& path, int lines) {
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  std::size_t start = text.size();
  for (int k = 0; k < lines && start > 0; ++k) {
    const std::size_t newline = text.rfind('\n', start - 1);
    start = newline == std::string::npos ? 0 : newline;
  }
  if (start < text.size() && text[start] == '\n') ++start;
  std::string tail = text.substr(start);
  for (char& c : tail) if (c == '\n') c = ' ';
  return tail;
}

// Why a program that printed nothing may have failed: the space left where it writes.
std::string FreeSpaceText(const std::string& dir) {
  struct statvfs fs {};
  if (::statvfs(dir.c_str(), &fs) != 0) return "";
  const double free_bytes = static_cast<double>(fs.f_bavail) * static_cast<double>(fs.f_frsize);
  std::ostringstream out;
  if (free_bytes < 1 << 20)
    out << "the disk is full (" << static_cast<long long>(free_bytes) << " bytes free)";
  else
    out << static_cast<long long>(free_bytes / (1 << 20)) << " MiB free on the disk";
  return out.str();
}

std::string Text(double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

}  // namespace

bool ProgramOnPath(const std::string& program) { return !FindProgram(program).empty(); }

ProgramRun RunProgram(const std::vector<std::string>& argv, const std::string& cwd, const std::string& log_path,
                      const std::function<bool()>& stop) {
  ProgramRun run;
  const std::string program = argv.empty() ? "" : FindProgram(argv[0]);
  if (program.empty()) {
    run.error = (argv.empty() ? std::string("no program") : argv[0]) + " is not installed (not on PATH)";
    return run;
  }
  // Everything the child needs is prepared before fork: after it, only
  // async-signal-safe calls (this process has other threads).
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  // The log is opened here, not in the child, so that a log that cannot be written
  // (a full disk) is reported with its reason instead of as exit 127.
  const int log = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log < 0) {
    run.error = "cannot write " + argv[0] + "'s log: " + std::strerror(errno);
    return run;
  }
  const pid_t parent = ::getpid();
  const pid_t child = ::fork();
  if (child < 0) {
    run.error = std::string("fork failed: ") + std::strerror(errno);
    ::close(log);
    return run;
  }
  if (child == 0) {
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);  // the parent died before prctl
    if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) ::_exit(127);
    const int null = ::open("/dev/null", O_RDONLY);
    if (null < 0) ::_exit(127);
    ::dup2(null, 0);
    ::dup2(log, 1);
    ::dup2(log, 2);
    ::execv(program.c_str(), args.data());
    ::_exit(127);
  }
  ::close(log);
  ::setpgid(child, child);  // also here: the group exists before we might signal it
  run.started = true;
  using Clock = std::chrono::steady_clock;
  Clock::time_point kill_at{};
  int status = 0;
  for (;;) {
    const pid_t done = ::waitpid(child, &status, WNOHANG);
    if (done == child) break;
    if (done < 0 && errno != EINTR) {
      run.error = std::string("waitpid failed: ") + std::strerror(errno);
      ::kill(-child, SIGKILL);
      ::waitpid(child, &status, 0);
      break;
    }
    if (!run.stopped && stop && stop()) {
      run.stopped = true;
      ::kill(-child, SIGTERM);
      kill_at = Clock::now() + std::chrono::seconds(2);
    } else if (run.stopped && Clock::now() > kill_at) {
      ::kill(-child, SIGKILL);
      kill_at = Clock::now() + std::chrono::hours(1);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (WIFEXITED(status)) run.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) run.signal = WTERMSIG(status);
  return run;
}

VideoResult EncodeVideo(const std::string& frames_dir, double fps, const std::string& output, std::string& message,
                        const std::function<bool()>& stop) {
  if (!FfmpegAvailable()) {
    message = "ffmpeg is not installed (apt-get install ffmpeg); the frames are written, the video is not";
    return VideoResult::kNoFfmpeg;
  }
  const std::string tmp = output + ".tmp", log = output + ".log.tmp";
  std::error_code ignored;
  std::filesystem::remove(log, ignored);
  const std::vector<std::string> argv = {"ffmpeg", "-nostdin", "-y", "-loglevel", "error", "-framerate", Text(fps),
                                         "-i", frames_dir + "/%06d.png", "-c:v", "libx264", "-pix_fmt", "yuv420p",
                                         "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-f", "mp4", tmp};
  const ProgramRun run = RunProgram(argv, "", log, stop);
  const std::string said = Tail(log, 5);
  std::filesystem::remove(log, ignored);
  if (!run.Succeeded()) std::filesystem::remove(tmp, ignored);
  if (run.stopped) return VideoResult::kStopped;
  if (!run.started) throw std::runtime_error("video: " + run.error);
  if (run.signal) throw std::runtime_error("video: ffmpeg was killed by signal " + std::to_string(run.signal));
  if (run.exit_code != 0) {
    // ffmpeg's own message, or, when it could not even write that, the disk's state.
    std::string why = said;
    if (why.empty()) {
      const std::filesystem::path dir = std::filesystem::path(output).parent_path();
      const std::string space = FreeSpaceText(dir.empty() ? "." : dir.string());
      why = "it printed nothing" + (space.empty() ? std::string() : "; " + space);
    }
    throw std::runtime_error("video: ffmpeg failed (exit " + std::to_string(run.exit_code) + "): " + why);
  }
  std::filesystem::rename(tmp, output);
  message = "wrote " + output;
  return VideoResult::kWritten;
}

}  // namespace anticipate::render
