#pragma once
// The benchmark's report on task families, from run records: success over the runs
// on instances that are feasible in the model, with a 95% Wilson interval, per route
// class; median iterations, samples and wall over solved runs; unsolved runs grouped
// by how they ended; infeasible instances counted apart (and whether the solver said
// so). One row per family, split, backend, configuration, planner and variant.
#include <nlohmann/json.hpp>

#include <ostream>
#include <vector>

#include "experiment/record.h"

namespace anticipate::experiment {

struct WilsonInterval {
  double lo = 0, hi = 1;
};
// 95% Wilson score interval of `successes` out of `trials` (0..1 for no trials).
WilsonInterval Wilson95(int successes, int trials);

std::vector<nlohmann::json> FamilyRows(const std::vector<RunRecord>& records);
void PrintFamilyReport(std::ostream& out, const std::vector<nlohmann::json>& rows);
// The rows as a markdown table (docs/families.md and bench/results/families/).
std::string FamilyMarkdown(const std::vector<nlohmann::json>& rows);

}  // namespace anticipate::experiment
