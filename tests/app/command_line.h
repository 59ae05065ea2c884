#pragma once
// Running the `anticipate` program from a test, as a user would.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace anticipate::testing {

struct CommandRun {
  int code;
  std::string output;  // stdout and stderr
};

inline CommandRun Anticipate(const std::string& args) {
  const std::string command = std::string(ANTICIPATE_BINARY) + " " + args + " 2>&1";
  CommandRun run{-1, ""};
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return run;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe)) run.output += buffer.data();
  const int status = pclose(pipe);
  run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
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

}  // namespace anticipate::testing
