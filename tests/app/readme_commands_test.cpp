// The commands README.md shows, checked as a user would copy them: every synopsis line
// names a real command and only options that command takes, and every example line
// (no placeholder) runs as written, with `anticipate` on PATH as scripts/setup.sh puts
// it there. The two set-up commands are what CI itself runs (.ci/run), not repeated.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/command_line.h"

namespace anticipate::testing {
namespace {

// Indented code lines of README.md that invoke the program, continuation lines joined.
std::vector<std::string> ReadmeCommands() {
  std::ifstream in(std::string(ANTICIPATE_SOURCE_DIR) + "/README.md");
  std::vector<std::string> commands;
  std::string line;
  bool open = false;
  while (std::getline(in, line)) {
    const bool code = line.rfind("    ", 0) == 0;
    std::string text = code ? line.substr(4) : "";
    if (open && code && text.rfind("    ", 0) == 0) {  // a continuation of the synopsis line above
      commands.back() += " " + text.substr(text.find_first_not_of(' '));
      continue;
    }
    open = false;
    if (!code) continue;
    for (const std::string prefix : {"anticipate ", "./build/app/anticipate "})
      if (text.rfind(prefix, 0) == 0) {
        const std::size_t comment = text.find("  #");
        commands.push_back(text.substr(prefix.size(), comment == std::string::npos ? std::string::npos : comment - prefix.size()));
        open = true;
      }
  }
  return commands;
}

// A synopsis line: it has a placeholder (an upper-case word or [options]).
bool IsSynopsis(const std::string& command) {
  return std::regex_search(command, std::regex(R"(\[|\b[A-Z][A-Z0-9_]*\b|\|)"));
}

TEST(ReadmeCommands, TheReadmeShowsTheCommandLine) {
  const auto commands = ReadmeCommands();
  EXPECT_GE(commands.size(), 10u) << "README.md's synopsis was not found (indented `anticipate ...` lines)";
}

TEST(ReadmeCommands, EverySynopsisLineNamesACommandAndItsOwnOptions) {
  for (const std::string& command : ReadmeCommands()) {
    if (!IsSynopsis(command)) continue;
    std::istringstream words(command);
    std::string name;
    words >> name;
    const CommandRun help = Anticipate(name + " --help");
    EXPECT_EQ(help.code, 0) << "README shows `anticipate " << command << "`, but `" << name
                            << " --help` says:\n" << help.output;
    static const std::regex option(R"(--[a-z][a-z-]*)");
    for (std::sregex_iterator it(command.begin(), command.end(), option), end; it != end; ++it)
      EXPECT_NE(help.output.find(it->str()), std::string::npos)
          << "README shows `" << it->str() << "` for `anticipate " << name << "`, which its --help does not list";
  }
}

TEST(ReadmeCommands, EveryExampleRunsAsWrittenFromTheRepository) {
  // As scripts/setup.sh leaves it: the program on PATH, commands run from the root.
  const std::string bin = std::filesystem::path(ANTICIPATE_BINARY).parent_path().string();
  int examples = 0;
  for (const std::string& command : ReadmeCommands()) {
    if (IsSynopsis(command)) continue;
    ++examples;
    // ./build/app/anticipate of the README is this build's program, found on PATH.
    const CommandRun run =
        Shell("cd " + std::string(ANTICIPATE_SOURCE_DIR) + " && PATH=" + bin + ":$PATH anticipate " + command);
    EXPECT_TRUE(run.code == 0 || run.code == 3) << "`anticipate " << command << "` exited " << run.code << ":\n"
                                                << run.output;
  }
  EXPECT_GE(examples, 1);
}

}  // namespace
}  // namespace anticipate::testing
