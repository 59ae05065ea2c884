#include "experiment/aggregate.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>
#include <thread>
#include <tuple>

using nlohmann::json;

namespace anticipate::experiment {

double Median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

namespace {

// A group is a spec apart from its seed: a run that threw before it knew its scene's
// name still counts in its group.
using Key = std::tuple<std::string, std::string, std::string, std::string, std::string>;

Key KeyOf(const RunRecord& r) {
  std::string overrides;
  for (const auto& [name, value] : r.spec.overrides) overrides += name + "=" + value + ";";
  return {r.spec.scene, r.spec.backend, r.spec.config, overrides, r.spec.variant};
}

json Summarise(const std::vector<const RunRecord*>& runs) {
  std::string scene = runs.front()->spec.scene, planner;
  for (const RunRecord* r : runs) {
    if (!r->scene_name.empty()) scene = r->scene_name;
    if (!r->planner.empty()) planner = r->planner;
    if (!r->scene_name.empty() && !r->planner.empty()) break;
  }
  const RunSpec& spec = runs.front()->spec;
  std::vector<double> wall, iterations, sim, steps, physics;
  int solved = 0, failed = 0;
  long all_steps = 0;
  double all_wall = 0, first_start = INFINITY, last_finish = -INFINITY, peak = 0;
  for (const RunRecord* r : runs) {
    all_steps += r->steps;
    all_wall += r->wall_seconds;
    first_start = std::min(first_start, r->started);
    last_finish = std::max(last_finish, r->finished);
    peak = std::max(peak, r->peak_rss_mb);
    if (r->failed()) ++failed;
    if (!r->solved) continue;
    ++solved;
    wall.push_back(r->wall_seconds);
    iterations.push_back(r->iterations);
    sim.push_back(r->sim_seconds);
    steps.push_back(static_cast<double>(r->steps));
    physics.push_back(static_cast<double>(r->physics_steps));
  }
  return {{"scene", scene},
          {"backend", spec.backend},
          {"config", spec.config},
          {"planner", planner},
          {"variant", spec.variant},
          {"seeds", runs.size()},
          {"solved", solved},
          {"failed", failed},
          {"iterations_median", Median(iterations)},
          {"sim_seconds_median", Median(sim)},
          {"steps_median", Median(steps)},
          {"physics_steps_median", Median(physics)},
          {"steps_per_second", all_wall > 0 ? all_steps / all_wall : 0.0},
          {"wall_median", Median(wall)},
          {"wall_min", wall.empty() ? NAN : *std::min_element(wall.begin(), wall.end())},
          {"wall_max", wall.empty() ? NAN : *std::max_element(wall.begin(), wall.end())},
          {"wall_total", runs.empty() ? 0.0 : last_finish - first_start},
          {"peak_rss_mb", peak}};
}

std::string Cell(const json& v, int precision) {
  if (!v.is_number() || std::isnan(v.get<double>())) return "-";
  std::ostringstream o;
  o << std::fixed << std::setprecision(precision) << v.get<double>();
  return o.str();
}

}  // namespace

std::vector<json> AggregateRows(const std::vector<RunRecord>& records) {
  std::vector<Key> order;
  std::map<Key, std::vector<const RunRecord*>> groups;
  for (const auto& r : records) {
    const Key key = KeyOf(r);
    auto& runs = groups[key];
    if (runs.empty()) order.push_back(key);
    runs.push_back(&r);
  }
  std::vector<json> rows;
  for (const auto& key : order) rows.push_back(Summarise(groups[key]));
  return rows;
}

json AggregateJson(const std::vector<RunRecord>& records) {
  const std::vector<json> rows = AggregateRows(records);
  json scaling = json::object();
  const json* one = nullptr;
  const json* many = nullptr;
  int threads = 0;
  for (const auto& row : rows) {
    const std::string v = row["variant"].get<std::string>();
    if (v == "threads=1") {
      one = &row;
    } else if (v.rfind("threads=", 0) == 0) {
      // A record's variant is text from a file: only a whole number > 1 is a thread count.
      int t = 0;
      const auto [end, ec] = std::from_chars(v.data() + 8, v.data() + v.size(), t);
      if (ec == std::errc() && end == v.data() + v.size() && t > 1) many = &row, threads = t;
    }
  }
  if (one && many && (*many)["wall_total"].get<double>() > 0) {
    scaling["threads"] = {{"threads", threads},
                          {"speedup", (*one)["wall_total"].get<double>() / (*many)["wall_total"].get<double>()},
                          {"hardware_threads", std::thread::hardware_concurrency()}};
  }
  return {{"rows", rows}, {"scaling", scaling}, {"hardware_threads", std::thread::hardware_concurrency()}};
}

void PrintHeader(std::ostream& out) {
  out << std::left << std::setw(24) << "scene" << std::setw(9) << "backend" << std::setw(8) << "config"
      << std::setw(16) << "planner" << std::setw(18) << "variant" << std::right << std::setw(8) << "solved"
      << std::setw(6) << "iter" << std::setw(10) << "sim s" << std::setw(10) << "steps" << std::setw(10) << "phys st"
      << std::setw(10) << "kstep/s" << std::setw(9) << "wall med" << std::setw(9) << "min" << std::setw(9) << "max"
      << std::setw(8) << "RSS MB" << "\n";
}

void PrintRow(std::ostream& out, const json& j) {
  // A name wider than its column still leaves a space before the next one.
  const auto cell = [&](const std::string& text, int width) {
    out << std::left << std::setw(width - 1) << text << ' ';
  };
  cell(j["scene"].get<std::string>(), 24);
  cell(j["backend"].get<std::string>(), 9);
  cell(j["config"].get<std::string>(), 8);
  cell(j["planner"].get<std::string>(), 16);
  cell(j["variant"].get<std::string>(), 18);
  out << std::right << std::setw(4) << j["solved"].get<int>()
      << "/" << std::left << std::setw(3) << j["seeds"].get<int>() << std::right << std::setw(6)
      << Cell(j["iterations_median"], 1) << std::setw(10) << Cell(j["sim_seconds_median"], 1) << std::setw(10)
      << Cell(j["steps_median"], 0) << std::setw(10) << Cell(j["physics_steps_median"], 0) << std::setw(10)
      << Cell(json(j["steps_per_second"].get<double>() / 1000), 0) << std::setw(9) << Cell(j["wall_median"], 3)
      << std::setw(9) << Cell(j["wall_min"], 3) << std::setw(9) << Cell(j["wall_max"], 3) << std::setw(8)
      << Cell(j["peak_rss_mb"], 0);
  if (j.value("failed", 0) > 0) out << "  (" << j["failed"].get<int>() << " failed)";
  out << std::endl;  // rows as they finish
}

std::string CsvText(const std::vector<json>& rows) {
  static const char* keys[] = {"scene", "backend", "config", "planner", "variant", "seeds", "solved",
                               "iterations_median", "sim_seconds_median", "steps_median", "physics_steps_median",
                               "steps_per_second", "wall_median", "wall_min", "wall_max", "wall_total",
                               "peak_rss_mb", "failed"};
  std::ostringstream csv;
  for (std::size_t k = 0; k < std::size(keys); ++k) csv << (k ? "," : "") << keys[k];
  csv << "\n";
  for (const auto& row : rows) {
    for (std::size_t k = 0; k < std::size(keys); ++k) {
      const json& v = row.contains(keys[k]) ? row[keys[k]] : json(nullptr);
      const bool missing = v.is_null() || (v.is_number_float() && std::isnan(v.get<double>()));
      csv << (k ? "," : "") << (v.is_string() ? v.get<std::string>() : missing ? "" : v.dump());
    }
    csv << "\n";
  }
  return csv.str();
}

std::vector<std::string> FailureLines(const std::vector<RunRecord>& records) {
  std::vector<std::string> out;
  for (const auto& r : records)
    if (r.failed())
      out.push_back("run " + std::to_string(r.index) + " (" + r.spec.scene + ", " + r.spec.backend + ", " +
                    r.spec.config + ", seed " + std::to_string(r.spec.seed) + "): " + r.error);
  return out;
}

}  // namespace anticipate::experiment
