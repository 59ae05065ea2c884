#pragma once
// Aggregation is a separate step over run records (a sweep's JSON lines): runs are
// grouped by scene, backend, configuration, planner and variant, in the order the
// groups first appear, and each group becomes one row of medians over its solved
// runs. `anticipate bench` prints and writes these rows; `anticipate aggregate
// RUNS.jsonl` recomputes them from the records alone.
#include <nlohmann/json.hpp>

#include <ostream>
#include <string>
#include <vector>

#include "experiment/record.h"

namespace anticipate::experiment {

// One row per group: scene, backend, config, planner, variant, seeds (runs), solved,
// failed (runs that threw), iterations/sim_seconds/steps/physics_steps medians over
// solved runs, steps_per_second (all runs' steps over their summed wall), wall
// median/min/max over solved runs, wall_total (first start to last finish) and
// peak_rss_mb (the largest).
std::vector<nlohmann::json> AggregateRows(const std::vector<RunRecord>& records);

// {"rows": [...], "scaling": {...}, "hardware_threads": N}. `scaling.threads` is
// there when the records hold variants "threads=1" and "threads=N" of one group:
// the wall_total ratio.
nlohmann::json AggregateJson(const std::vector<RunRecord>& records);

void PrintHeader(std::ostream& out);
void PrintRow(std::ostream& out, const nlohmann::json& row);
std::string CsvText(const std::vector<nlohmann::json>& rows);

// "run 3 (scene, backend, config, seed 2): message" for every failed record.
std::vector<std::string> FailureLines(const std::vector<RunRecord>& records);

double Median(std::vector<double> values);  // NaN for none

}  // namespace anticipate::experiment
