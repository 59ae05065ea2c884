#pragma once
// Running the `anticipate` program from a test, as a user would.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/temp_paths.h"

namespace anticipate::testing {


struct CommandRun {
  int code;
  std::string output;  // stdout and stderr
};

// Runs a shell command line (sh -c), stdout and stderr captured.
inline CommandRun Shell(const std::string& line) {
  const std::string command = "( " + line + " ) 2>&1";
  CommandRun run{-1, ""};
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return run;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe)) run.output += buffer.data();
  const int status = pclose(pipe);
  run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

inline CommandRun Anticipate(const std::string& args) { return Shell(std::string(ANTICIPATE_BINARY) + " " + args); }

// An empty temporary folder's name, unique to this test process (nothing made there;
// removed at exit, RemovedAtExit).
inline std::string FreshFolder(const std::string& name) {
  const std::string dir = RemovedAtExit(::testing::TempDir() + "/anticipate_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

// Starts `anticipate args...` without waiting (no shell: the pid is the program's),
// stdout and stderr to `log`, with `path_prefix:` before PATH if given. Returns the
// pid, or -1.
inline pid_t StartAnticipate(const std::vector<std::string>& args, const std::string& log,
                             const std::string& path_prefix = "") {
  std::vector<std::string> argv = {ANTICIPATE_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> raw;
  for (auto& a : argv) raw.push_back(a.data());
  raw.push_back(nullptr);
  const char* old_path = std::getenv("PATH");
  const std::string path = path_prefix.empty() ? std::string(old_path ? old_path : "")
                                               : path_prefix + ":" + (old_path ? old_path : "");
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
    }
    setenv("PATH", path.c_str(), 1);
    execv(raw[0], raw.data());
    _exit(127);
  }
  return pid;
}

// Waits for a process started by StartAnticipate: its exit code, or 128 + the
// signal that ended it (as a shell reports it).
inline int WaitExit(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1;
}

// The whole file, or "" when it cannot be read.
inline std::string ReadFile(const std::string& path) {
  std::string text;
  if (FILE* f = std::fopen(path.c_str(), "rb")) {
    std::array<char, 4096> buffer{};
    std::size_t n;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), f)) > 0) text.append(buffer.data(), n);
    std::fclose(f);
  }
  return text;
}

// A run folder's name, unique to this test process and normalised (it marks the
// processes: ffmpeg's command line names the run's staging folder beside it), with
// whatever an earlier process of the same pid left under that name removed.
inline std::string FreshRunFolder(const std::string& suite, const std::string& name) {
  namespace fs = std::filesystem;
  const std::string dir =
      fs::path(::testing::TempDir() + "/anticipate_" + suite + "_" + name + "_" + std::to_string(getpid())).lexically_normal();
  const std::string base = fs::path(dir).filename().string();
  std::vector<fs::path> old;
  for (const auto& entry : fs::directory_iterator(fs::path(dir).parent_path()))
    if (entry.path().filename().string().rfind(base, 0) == 0) old.push_back(entry.path());
  for (const auto& path : old) fs::remove_all(path);
  return RemovedAtExit(dir);
}

// Temporaries inside the run folder `dir`, and what runs leave beside it (names that
// start with dir's name and a dot: lock, staging, set-aside folders).
inline std::vector<std::string> Leftovers(const std::string& dir) {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  if (fs::exists(dir))
    for (const auto& entry : fs::recursive_directory_iterator(dir))
      if (entry.path().filename().string().find(".tmp") != std::string::npos) out.push_back(entry.path().string());
  const std::string base = fs::path(dir).filename().string();
  for (const auto& entry : fs::directory_iterator(fs::path(dir).parent_path())) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(base + ".", 0) == 0) out.push_back(entry.path().string());
  }
  return out;
}

// Processes other than this one whose command line contains `marker` (ffmpeg and
// gnuplot name the staging folder).
inline std::vector<int> ProcessesWith(const std::string& marker) {
  std::vector<int> out;
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline = ReadFile(entry.path().string() + "/cmdline");
    for (char& c : cmdline)
      if (c == '\0') c = ' ';
    if (cmdline.find(marker) != std::string::npos && std::stoi(name) != getpid()) out.push_back(std::stoi(name));
  }
  return out;
}

}  // namespace anticipate::testing
