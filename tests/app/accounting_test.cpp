// One accounting of steps (issue 25, docs/outputs.md): the solve line, summary.json,
// the plot titles and trajectory.csv count the same steps; no empty gnuplot.log.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/app/command_line.h"

namespace {

namespace fs = std::filesystem;
using anticipate::testing::Anticipate;
using anticipate::testing::CommandRun;
using anticipate::testing::ReadFile;

TEST(Accounting, TheSolveLineSummaryPlotsAndTrajectoryAgree) {
  const std::string dir = anticipate::testing::FreshFolder("accounting");
  const CommandRun run = Anticipate("solve paper_arm2dof --backend analytic --set early_stopping=false --plots --out " +
                                    dir);
  ASSERT_EQ(run.code, 0) << run.output;
  const auto summary = nlohmann::json::parse(ReadFile(dir + "/summary.json"));
  const auto& steps = summary["steps_by_kind"];
  const long learning = steps["learning"], validation = steps["validation"], execution = steps["execution"];
  EXPECT_EQ(learning + validation + execution, summary["sim_steps"].get<long>());
  EXPECT_EQ(learning, summary["td_samples"].get<long>());
  EXPECT_GT(learning, 0);
  EXPECT_GT(validation, 0);
  const auto& seconds = summary["sim_seconds_by_kind"];
  EXPECT_NEAR(seconds["learning"].get<double>() + seconds["validation"].get<double>() +
                  seconds["execution"].get<double>(),
              summary["sim_seconds"].get<double>(), 1e-6);
  // The solve line names the same parts.
  std::ostringstream parts;
  parts << summary["sim_steps"].get<long>() << " steps, ";
  EXPECT_NE(run.output.find(parts.str()), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("(" + std::to_string(learning) + " learning, " + std::to_string(validation) +
                            " validation, " + std::to_string(execution) + " executed; the last execution " +
                            std::to_string(steps["last_execution"].get<long>()) + " steps"),
            std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("1 iteration,"), std::string::npos) << run.output;
  // trajectory.csv: its header and one row per counted row.
  std::stringstream csv(ReadFile(dir + "/trajectory.csv"));
  long rows = -1;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, summary["trajectory_rows"].get<long>());
  // Each subtask line's TD samples are its plot title's.
  const std::string gp = ReadFile(dir + "/plots/learning.gp");
  std::size_t at = 0;
  int lines = 0;
  while ((at = run.output.find(" TD samples, ", at)) != std::string::npos) {
    const std::size_t start = run.output.rfind(", ", at - 1) + 2;
    const std::string samples = run.output.substr(start, at - start);
    if (samples != "0")  // a subtask without learning trials has no learning plot
      EXPECT_NE(gp.find(" learning trials, " + samples + " TD samples, "), std::string::npos) << samples << "\n" << gp;
    at += 1;
    ++lines;
  }
  EXPECT_GT(lines, 0) << run.output;
  // gnuplot had nothing to say: no log.
  if (fs::exists(dir + "/plots/states.png")) EXPECT_FALSE(fs::exists(dir + "/plots/gnuplot.log"));
  fs::remove_all(dir);
}

}  // namespace
