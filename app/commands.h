#pragma once
// The subcommands of `anticipate`; each parses its own options and returns the exit code.
#include <string>
#include <vector>

namespace anticipate::app {

int RunCheck(const std::vector<std::string>& args);
int RunPlan(const std::vector<std::string>& args);
int RunSolve(const std::vector<std::string>& args);
int RunCrosscheck(const std::vector<std::string>& args);
int RunRender(const std::vector<std::string>& args);

}  // namespace anticipate::app
