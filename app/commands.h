#pragma once
// The subcommands of `anticipate`; each parses its own options and returns the exit code.
#include <boost/program_options.hpp>

#include <string>
#include <utility>
#include <vector>

namespace anticipate::app {

// Parses "SCENE [options]" for command `name` into `vm`, adding --help and the
// positional SCENE to `options`; returns false (after printing help) for --help.
bool ParseScene(const std::string& name, const std::string& summary, const std::vector<std::string>& args,
                boost::program_options::options_description& options, boost::program_options::variables_map& vm);

// `--NAME a=1 --NAME b=2` as (name, value) pairs, in order; po::error for an item
// without '='.
std::vector<std::pair<std::string, std::string>> ParseSettingList(const boost::program_options::variables_map& vm,
                                                                  const std::string& option);
// "a,b,,c" -> {a, b, c}.
std::vector<std::string> SplitList(const std::string& list);

// `anticipate --version`: version, commit and build options (app/version.cpp.in).
std::string VersionText();

int RunCheck(const std::vector<std::string>& args);
int RunPlan(const std::vector<std::string>& args);
int RunSolve(const std::vector<std::string>& args);
int RunCrosscheck(const std::vector<std::string>& args);
int RunRender(const std::vector<std::string>& args);
int RunBench(const std::vector<std::string>& args);
int RunChain(const std::vector<std::string>& args);
int RunSettings(const std::vector<std::string>& args);
int RunFamily(const std::vector<std::string>& args);
int RunAggregate(const std::vector<std::string>& args);

}  // namespace anticipate::app
