// `solve --plots`'s learning curves (app/plots.cpp), from the command line: one data
// row per recorded greedy rollout, exactly trace.jsonl's curve; none for a run that
// trained nothing; the data and scripts without gnuplot too; scene names safe in file
// names and quoted in the gnuplot script.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/command_line.h"

namespace {

namespace fs = std::filesystem;
using anticipate::testing::Anticipate;
using anticipate::testing::CommandRun;
using anticipate::testing::ReadFile;
using anticipate::testing::Shell;
using nlohmann::json;

const std::string kScenes = std::string(ANTICIPATE_SOURCE_DIR) + "/scenes/";

std::string Fresh(const std::string& name) { return anticipate::testing::FreshFolder("plots_" + name); }

bool GnuplotInstalled() { return Shell("command -v gnuplot").code == 0; }

// The rule app/plots.cpp states for file names: [A-Za-z0-9._+-] kept, the rest '_'.
std::string Stem(const std::string& name) {
  std::string out;
  for (char c : name)
    out += std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '+' || c == '.' ? c : '_';
  return out;
}

struct Curve {
  std::string stem;  // learning_<iteration>_<from>_<to>
  json points;       // trace.jsonl's "curve"
};

// The subtasks of trace.jsonl, split into those that ran learning trials (with the
// file stem their plot must have) and the number that did not.
std::vector<Curve> TrainedSubtasks(const std::string& dir, int& untrained) {
  std::ifstream in(dir + "/trace.jsonl");
  std::vector<Curve> out;
  std::set<std::string> stems;
  untrained = 0;
  std::string line;
  while (std::getline(in, line)) {
    const json j = json::parse(line);
    if (!j.contains("iteration")) continue;  // the header
    char iteration[16];
    std::snprintf(iteration, sizeof iteration, "%03d", j["iteration"].get<int>());
    for (const auto& sub : j["subtasks"]) {
      if (sub["trials"].get<int>() == 0) {
        ++untrained;
        continue;
      }
      const std::string edge = sub["edge"];
      const std::size_t arrow = edge.find("->");
      const std::string base =
          std::string("learning_") + iteration + "_" + Stem(edge.substr(0, arrow) + "_" + edge.substr(arrow + 2));
      std::string stem = base;
      for (int k = 2; !stems.insert(stem).second; ++k) stem = base + "_" + std::to_string(k);
      out.push_back({stem, sub["curve"]});
    }
  }
  return out;
}

// The rows of a learning_*.dat, comments skipped.
std::vector<std::vector<std::string>> Rows(const std::string& path) {
  std::istringstream in(ReadFile(path));
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream cells(line);
    std::vector<std::string> row;
    for (std::string cell; cells >> cell;) row.push_back(cell);
    rows.push_back(row);
  }
  return rows;
}

// Every row is its curve point: the same integers, the same doubles (written with 17
// digits, so read back exactly), NaN where trace.jsonl has null.
void ExpectRowsMatch(const std::string& plots, const Curve& c) {
  const auto rows = Rows(plots + "/" + c.stem + ".dat");
  ASSERT_EQ(rows.size(), c.points.size()) << c.stem;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const json& p = c.points[i];
    ASSERT_EQ(rows[i].size(), 5u) << c.stem << " row " << i;
    EXPECT_EQ(std::stol(rows[i][0]), p["trials"].get<long>()) << c.stem << " row " << i;
    EXPECT_EQ(std::stol(rows[i][1]), p["samples"].get<long>()) << c.stem << " row " << i;
    EXPECT_EQ(rows[i][2], p["reached"].get<bool>() ? "1" : "0") << c.stem << " row " << i;
    if (p["distance"].is_null()) {
      EXPECT_EQ(rows[i][3], "NaN") << c.stem << " row " << i;
    } else {
      EXPECT_EQ(std::stod(rows[i][3]), p["distance"].get<double>()) << c.stem << " row " << i;
    }
    EXPECT_EQ(std::stod(rows[i][4]), p["mean_abs_td"].get<double>()) << c.stem << " row " << i;
  }
}

std::vector<std::string> LearningFiles(const std::string& plots) {
  std::vector<std::string> out;
  for (const auto& f : fs::directory_iterator(plots))
    if (f.path().filename().string().rfind("learning", 0) == 0) out.push_back(f.path().filename().string());
  return out;
}

bool IsPng(const std::string& path) { return ReadFile(path).rfind("\x89PNG\r\n\x1a\n", 0) == 0; }

TEST(Plots, LearningCurvesAreTheTracesCurves) {
  const std::string dir = Fresh("trained");
  const CommandRun run = Anticipate("solve " + kScenes +
                                    "paper_arm2dof.yaml --backend analytic --set early_stopping=false -q --plots --out " + dir);
  ASSERT_EQ(run.code, 0) << run.output;
  int untrained = 0;
  const std::vector<Curve> curves = TrainedSubtasks(dir, untrained);
  ASSERT_GE(curves.size(), 2u) << "the run must train for this test to mean anything";
  const std::string plots = dir + "/plots";
  std::size_t rows = 0;
  for (const auto& c : curves) {
    ExpectRowsMatch(plots, c);
    rows += c.points.size();
  }
  EXPECT_GT(rows, curves.size());  // more than one rollout on some curve
  // Nothing for subtasks that did not train: learning.gp and a .dat per curve (and a
  // .png each where gnuplot runs), no more.
  const bool gnuplot = GnuplotInstalled();
  EXPECT_EQ(LearningFiles(plots).size(), 1 + curves.size() * (gnuplot ? 2 : 1)) << run.output;
  const std::string script = ReadFile(plots + "/learning.gp");
  for (const auto& c : curves) {
    EXPECT_NE(script.find("set output '" + c.stem + ".png'"), std::string::npos) << c.stem;
    EXPECT_NE(script.find("'" + c.stem + ".dat' using 2:"), std::string::npos) << "against TD samples: " << c.stem;
  }
  EXPECT_NE(run.output.find(std::to_string(curves.size()) + " learning curves"), std::string::npos) << run.output;
  // The data are checked above in any case; the PNGs only where gnuplot can draw them.
  if (gnuplot) {
    for (const auto& c : curves) EXPECT_TRUE(IsPng(plots + "/" + c.stem + ".png")) << c.stem << "\n" << run.output;
  } else {
    EXPECT_NE(run.output.find("gnuplot is not installed"), std::string::npos) << run.output;
  }
  if (!HasFailure()) fs::remove_all(dir);  // kept to look at when the test fails
}

TEST(Plots, WithoutGnuplotTheDataAndScriptsAreStillWritten) {
  const std::string dir = Fresh("no_gnuplot");
  // No PATH: gnuplot (the only program --plots runs) is not found.
  const CommandRun run = Shell("PATH=/nonexistent-anticipate " + std::string(ANTICIPATE_BINARY) + " solve " + kScenes +
                               "paper_arm2dof.yaml --backend analytic --set early_stopping=false -q --plots --out " + dir);
  ASSERT_EQ(run.code, 0) << run.output;
  EXPECT_NE(run.output.find("gnuplot is not installed, so no PNGs"), std::string::npos) << run.output;
  int untrained = 0;
  const std::vector<Curve> curves = TrainedSubtasks(dir, untrained);
  ASSERT_FALSE(curves.empty());
  for (const auto& c : curves) {
    ExpectRowsMatch(dir + "/plots", c);
    EXPECT_FALSE(fs::exists(dir + "/plots/" + c.stem + ".png")) << c.stem;
  }
  EXPECT_FALSE(ReadFile(dir + "/plots/learning.gp").empty());
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(Plots, NoLearningCurveWithoutLearningTrials) {
  const std::string dir = Fresh("prior");
  // With early stopping the model prior reaches every subgoal: no trial is run.
  const CommandRun run = Anticipate("solve " + kScenes + "paper_arm2dof.yaml --backend analytic -q --plots --out " + dir);
  ASSERT_EQ(run.code, 0) << run.output;
  int untrained = 0;
  ASSERT_TRUE(TrainedSubtasks(dir, untrained).empty()) << "this run must not train";
  EXPECT_GT(untrained, 0);
  EXPECT_TRUE(LearningFiles(dir + "/plots").empty());
  EXPECT_NE(run.output.find("no learning curves (no subtask ran a learning trial"), std::string::npos) << run.output;
  EXPECT_FALSE(ReadFile(dir + "/plots/plots.gp").empty());  // the rest of --plots is still there
  if (GnuplotInstalled()) {
    EXPECT_TRUE(IsPng(dir + "/plots/states.png")) << run.output;
  }
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(Plots, LearningScriptQuotesSceneNames) {
  const std::string dir = Fresh("names");
  fs::create_directories(dir + "_scene");
  // good_tiny with names that would run a command or start one (backquotes, a quote,
  // a newline), and a '/' and '..' that would leave the folder in a file name.
  const std::string a = "a'`touch PWNED`@/..", b = "b\\nsystem 'touch PWNED'";
  const std::string scene = dir + "_scene/hostile.yaml";
  std::ofstream(scene) << "name: \"tiny' `touch PWNED` @x\"\n"
                       << "variables:\n  - {name: x, unit: m}\n  - {name: y, unit: m}\n"
                       << "inputs:\n  - {name: u, unit: m/s, max: 1}\n"
                       << "invariant: {x: [0, 1], y: [0, 1]}\n"
                       << "locations:\n  - name: \"" << a << "\"\n    flow: {x: u}\n  - name: \"" << b
                       << "\"\n    flow: {y: u}\n"
                       << "transitions:\n  - from: \"" << a << "\"\n    to: \"" << b
                       << "\"\n    guard: [{variable: x, equals: 0.5, tolerance: 0.01}]\n"
                       << "task:\n  initial: {location: \"" << a << "\", state: {x: 0, y: 0}}\n"
                       << "  final: {location: \"" << b << "\", state: {x: 0.5, y: 1}, tolerance: 0.01}\n";
  const CommandRun run = Anticipate("solve " + scene + " --backend analytic --set early_stopping=false -q --plots --out " + dir);
  ASSERT_EQ(run.code, 0) << run.output;
  int untrained = 0;
  const std::vector<Curve> curves = TrainedSubtasks(dir, untrained);
  ASSERT_FALSE(curves.empty()) << "the run must train for this test to mean anything";
  const std::string plots = dir + "/plots";
  for (const auto& c : curves) ExpectRowsMatch(plots, c);  // the newline starts no data row
  for (const auto& f : fs::recursive_directory_iterator(dir)) {
    const std::string name = f.path().filename().string();
    EXPECT_EQ(name, Stem(name)) << "unsafe file name " << name;
    EXPECT_NE(name, "PWNED") << "a name ran a command: " << f.path();
  }
  EXPECT_FALSE(fs::exists(dir + "_scene/PWNED"));
  EXPECT_FALSE(fs::exists("PWNED"));
  const std::string script = ReadFile(plots + "/learning.gp");
  ASSERT_FALSE(script.empty());
  EXPECT_EQ(script.find('`'), std::string::npos) << script;
  EXPECT_EQ(script.find('@'), std::string::npos) << script;
  // The title as single-quoted text: quotes doubled, backquote, '@' and newline '?'.
  EXPECT_NE(script.find("'tiny'' ?touch PWNED? ?x: iteration 1, subtask s0 -> sa''?touch PWNED?\?/..-b?system ''touch "
                        "PWNED'' in a''?touch PWNED?\?/..: "),
            std::string::npos)
      << script;
  std::istringstream lines(script);
  for (std::string line; std::getline(lines, line);) {
    EXPECT_EQ(std::count(line.begin(), line.end(), '\'') % 2, 0) << "unbalanced quotes: " << line;
    EXPECT_NE(line.rfind("system", 0), 0u) << "a name started a command: " << line;
  }
  if (GnuplotInstalled()) {
    EXPECT_EQ(run.output.find("gnuplot failed"), std::string::npos) << run.output << ReadFile(plots + "/gnuplot.log");
    for (const auto& c : curves) EXPECT_TRUE(IsPng(plots + "/" + c.stem + ".png")) << c.stem << "\n" << run.output;
  }
  fs::remove_all(dir + "_scene");
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
