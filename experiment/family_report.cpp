#include "experiment/family_report.h"

#include <cmath>
#include <algorithm>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "experiment/aggregate.h"

using nlohmann::json;

namespace anticipate::experiment {

WilsonInterval Wilson95(int k, int n) {
  if (n <= 0) return {0, 1};
  const double z = 1.959963984540054, p = static_cast<double>(k) / n;
  const double denom = 1 + z * z / n;
  const double centre = (p + z * z / (2.0 * n)) / denom;
  const double half = z * std::sqrt(p * (1 - p) / n + z * z / (4.0 * n * n)) / denom;
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::vector<json> FamilyRows(const std::vector<RunRecord>& records) {
  using Key = std::tuple<std::string, std::string, std::string, std::string, std::string, std::string>;
  std::vector<Key> order;
  std::map<Key, std::vector<const RunRecord*>> groups;
  for (const auto& r : records) {
    if (r.family.empty()) continue;
    const Key key{r.family, r.split, r.spec.backend, r.spec.config, r.planner, r.spec.variant};
    auto& g = groups[key];
    if (g.empty()) order.push_back(key);
    g.push_back(&r);
  }
  std::vector<json> rows;
  for (const auto& key : order) {
    const auto& runs = groups[key];
    std::set<int> instances, feasible_instances, infeasible_instances;
    int runs_feasible = 0, solved = 0, errors = 0, infeasible_runs = 0, infeasible_reported = 0;
    std::vector<double> iterations, wall, steps, samples;
    std::map<std::string, std::pair<int, int>> classes;  // solved, runs (feasible instances)
    std::map<std::string, int> failures;
    for (const RunRecord* r : runs) {
      instances.insert(r->instance);
      if (r->failed()) ++errors;
      if (!r->feasible) {
        infeasible_instances.insert(r->instance);
        ++infeasible_runs;
        if (r->status.find("infeasible") != std::string::npos) ++infeasible_reported;
        continue;
      }
      feasible_instances.insert(r->instance);
      ++runs_feasible;
      auto& c = classes[r->route_class];
      ++c.second;
      if (r->solved) {
        ++solved;
        ++c.first;
        iterations.push_back(r->iterations);
        wall.push_back(r->wall_seconds);
        steps.push_back(static_cast<double>(r->steps));
        samples.push_back(static_cast<double>(r->td_samples));
      } else {
        ++failures[r->failed() ? "error: " + r->error : r->status];
      }
    }
    const WilsonInterval ci = Wilson95(solved, runs_feasible);
    json class_rows = json::object();
    for (const auto& [name, c] : classes) class_rows[name] = {{"solved", c.first}, {"runs", c.second}};
    auto quantile_of = [](std::vector<double> v, double q) {
      if (v.empty()) return static_cast<double>(NAN);
      std::sort(v.begin(), v.end());
      return v[static_cast<std::size_t>(std::floor(q * (v.size() - 1) + 0.5))];
    };
    auto quantile = [&](double q) { return quantile_of(wall, q); };
    const auto& [family, split, backend, config, planner, variant] = key;
    rows.push_back({{"family", family},
                    {"split", split},
                    {"backend", backend},
                    {"config", config},
                    {"planner", planner},
                    {"variant", variant},
                    {"instances", instances.size()},
                    {"feasible_instances", feasible_instances.size()},
                    {"runs", runs_feasible},
                    {"solved", solved},
                    {"rate", runs_feasible ? static_cast<double>(solved) / runs_feasible : NAN},
                    {"ci95", {ci.lo, ci.hi}},
                    {"classes", class_rows},
                    {"iterations_median", Median(iterations)},
                    {"steps_median", Median(steps)},
                    {"wall_median", Median(wall)},
                    {"wall_q1", quantile(0.25)},
                    {"wall_q3", quantile(0.75)},
                    {"samples_median", Median(samples)},
                    {"samples_q1", quantile_of(samples, 0.25)},
                    {"samples_q3", quantile_of(samples, 0.75)},
                    {"failures", failures},
                    {"errors", errors},
                    {"infeasible_instances", infeasible_instances.size()},
                    {"infeasible_runs", infeasible_runs},
                    {"infeasible_reported", infeasible_reported}});
  }
  return rows;
}

namespace {
std::string Num(const json& v, int precision) {
  if (!v.is_number() || std::isnan(v.get<double>())) return "-";
  std::ostringstream o;
  o << std::fixed << std::setprecision(precision) << v.get<double>();
  return o.str();
}
std::string Rate(const json& row) {
  std::ostringstream o;
  o << row["solved"].get<int>() << "/" << row["runs"].get<int>();
  if (row["runs"].get<int>() > 0)
    o << " = " << Num(json(100 * row["rate"].get<double>()), 0) << "% [" << Num(json(100 * row["ci95"][0].get<double>()), 0)
      << "-" << Num(json(100 * row["ci95"][1].get<double>()), 0) << "]";
  return o.str();
}
std::string Classes(const json& row) {
  std::string out;
  for (const auto& [name, c] : row["classes"].items())
    out += (out.empty() ? "" : ", ") + name + " " + std::to_string(c["solved"].get<int>()) + "/" +
           std::to_string(c["runs"].get<int>());
  return out;
}
}  // namespace

void PrintFamilyReport(std::ostream& out, const std::vector<json>& rows) {
  for (const auto& row : rows) {
    out << row["family"].get<std::string>() << " " << row["split"].get<std::string>() << ", "
        << row["backend"].get<std::string>() << ", " << row["config"].get<std::string>() << ", "
        << row["planner"].get<std::string>();
    if (row["variant"] != "-") out << ", " << row["variant"].get<std::string>();
    out << ": " << row["feasible_instances"].get<int>() << " of " << row["instances"].get<int>()
        << " instances feasible; solved " << Rate(row) << "; by class: " << Classes(row) << "; median "
        << Num(row["iterations_median"], 1) << " iterations, " << Num(row["wall_median"], 3) << " s wall, "
        << Num(row["samples_median"], 0) << " TD samples (q1-q3 " << Num(row["samples_q1"], 0) << "-"
        << Num(row["samples_q3"], 0) << ")\n";
    for (const auto& [status, count] : row["failures"].items())
      out << "    not solved (" << count.get<int>() << "): " << status << "\n";
    if (row["infeasible_instances"].get<int>() > 0)
      out << "    infeasible in the model: " << row["infeasible_instances"].get<int>() << " instances, "
          << row["infeasible_reported"].get<int>() << " of " << row["infeasible_runs"].get<int>()
          << " runs reported it\n";
  }
}

std::string FamilyMarkdown(const std::vector<json>& rows) {
  std::ostringstream o;
  o << "| family | split | backend | config | planner | feasible instances | solved (95% CI) | by route class | "
       "iterations | wall (q1-q3) | TD samples (q1-q3) | infeasible |\n"
    << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& row : rows) {
    o << "| " << row["family"].get<std::string>() << " | " << row["split"].get<std::string>() << " | "
      << row["backend"].get<std::string>() << " | " << row["config"].get<std::string>() << " | "
      << row["planner"].get<std::string>() << (row["variant"] != "-" ? " " + row["variant"].get<std::string>() : "")
      << " | " << row["feasible_instances"].get<int>() << "/" << row["instances"].get<int>() << " | " << Rate(row)
      << " | " << Classes(row) << " | " << Num(row["iterations_median"], 1) << " | " << Num(row["wall_median"], 2)
      << " s (" << Num(row["wall_q1"], 2) << "-" << Num(row["wall_q3"], 2) << ") | "
      << Num(row["samples_median"], 0) << " (" << Num(row["samples_q1"], 0) << "-" << Num(row["samples_q3"], 0)
      << ") | " << row["infeasible_instances"].get<int>() << " (" << row["infeasible_reported"].get<int>() << "/"
      << row["infeasible_runs"].get<int>() << " reported) |\n";
  }
  return o.str();
}

}  // namespace anticipate::experiment
