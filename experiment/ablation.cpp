#include "experiment/ablation.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>
#include <tuple>

#include "experiment/aggregate.h"
#include "experiment/family_report.h"

using nlohmann::json;

namespace anticipate::experiment {

namespace {

// The modes' titles, in table order (AblationModes: each mode spelt once).
const std::vector<const char*>& Titles() {
  static const std::vector<const char*> titles = [] {
    std::vector<const char*> out;
    for (const AblationMode& m : AblationModes()) out.push_back(m.title);
    return out;
  }();
  return titles;
}


// A setting as recorded: a JSON bool, or the text of one, at its place in the tree
// (`path`, "/value/model_prior/enabled") or, in records from before the settings
// nested, under its flat name; `fallback` where a record predates the setting.
bool Flag(const json& config, const char* path, const char* flat, bool fallback) {
  if (!config.is_object()) return fallback;
  const json::json_pointer at(path);
  const json* v = config.contains(at) ? &config.at(at) : config.contains(flat) ? &config.at(flat) : nullptr;
  if (!v) return fallback;
  if (v->is_boolean()) return v->get<bool>();
  if (v->is_string()) return v->get<std::string>() == "true";
  return fallback;
}

// The variant without the --ablation component, so the three modes of one sweep meet
// in one row.
std::string BaseVariant(const std::string& variant) {
  std::string out;
  std::size_t start = 0;
  while (start <= variant.size()) {
    const std::size_t comma = std::min(variant.find(',', start), variant.size());
    const std::string part = variant.substr(start, comma - start);
    if (part.rfind(kAblationLabelPrefix, 0) != 0) out += (out.empty() ? "" : ",") + part;
    start = comma + 1;
  }
  return out.empty() ? "-" : out;
}

std::string Num(double v, int precision) {
  if (std::isnan(v)) return "-";
  std::ostringstream o;
  o << std::fixed << std::setprecision(precision) << v;
  return o.str();
}

std::string ModeCell(const json& m) {
  if (m.is_null()) return "-";
  const int runs = m["runs"].get<int>(), solved = m["solved"].get<int>();
  std::ostringstream o;
  o << solved << "/" << runs;
  if (runs > 0) o << " = " << Num(100.0 * solved / runs, 0) << "%";
  return o.str();
}

std::string CostCell(const json& m) {
  if (m.is_null() || m["solved"].get<int>() == 0) return "-";
  return Num(m["samples_median"].get<double>(), 0) + " / " + Num(m["wall_median"].get<double>(), 2) + " s";
}

std::string PairCell(const json& row, const char* name) {
  const json& p = row["paired"][name];
  if (p["pairs"].get<int>() == 0) return "-";
  return "+" + std::to_string(p["gained"].get<int>()) + " -" + std::to_string(p["lost"].get<int>()) + " of " +
         std::to_string(p["pairs"].get<int>());
}

}  // namespace

const std::vector<AblationMode>& AblationModes() {
  static const std::vector<AblationMode> modes = {{"model-only", "model only", "true", "false", "false"},
                                                  {"model+refit", "model + refit", "true", "false", "true"},
                                                  {"model+td", "model + TD", "true", "true", "false"},
                                                  {"learning-only", "learning only", "false", "true", "false"},
                                                  {"both", "both", "true", "true", "true"}};
  return modes;
}

const std::vector<std::string>& DefaultAblationModes() {
  static const std::vector<std::string> modes = {"model-only", "learning-only", "both"};
  return modes;
}

std::string LearningMode(const json& config) {
  const bool prior = Flag(config, "/value/model_prior/enabled", "model_prior", false),
             td = Flag(config, "/trainer/td_learning", "td_learning", true),
             refit = Flag(config, "/trainer/model_refit", "model_refit", false);  // records before model_refit: none
  const auto on = [](const char* text) { return std::string(text) == "true"; };
  for (const AblationMode& m : AblationModes())
    if (on(m.model_prior) == prior && on(m.td_learning) == td && on(m.model_refit) == refit) return m.title;
  // Left out of the table: learning with the refit, and neither.
  return td ? "learning + refit" : "neither";
}

std::vector<json> AblationRows(const std::vector<RunRecord>& records) {
  using Key = std::tuple<std::string, std::string, std::string, std::string, std::string, std::string>;
  using Pair = std::pair<std::string, std::uint64_t>;  // instance (or scene), seed
  struct Group {
    std::map<std::string, std::vector<const RunRecord*>> modes;  // one record per run
    std::map<std::string, std::map<Pair, bool>> solved;          // mode -> run -> solved
    std::map<std::string, int> errors, duplicates;               // per mode: left out
  };
  std::vector<Key> order;
  std::map<Key, Group> groups;
  for (const auto& r : records) {
    if (!r.feasible) continue;
    const bool family = !r.family.empty();
    const Key key{family ? r.family : r.scene_name, family ? r.split : "-", r.spec.backend, r.spec.config, r.planner,
                  BaseVariant(r.spec.variant)};
    auto [it, fresh] = groups.try_emplace(key);
    if (fresh) order.push_back(key);
    const std::string mode = LearningMode(r.config);
    // A run that threw says nothing about learning; a second record of the same run
    // (sweeps of one family aggregated together) would count it twice.
    if (r.failed()) {
      it->second.modes[mode];  // the mode ran, even where every run of it failed
      ++it->second.errors[mode];
      continue;
    }
    const Pair run{family ? std::to_string(r.instance) : r.spec.scene, r.spec.seed};
    if (!it->second.solved[mode].emplace(run, r.solved).second) {
      ++it->second.duplicates[mode];
      continue;
    }
    it->second.modes[mode].push_back(&r);
  }
  std::vector<json> rows;
  for (const auto& key : order) {
    const Group& g = groups[key];
    int present = 0;
    for (const char* m : Titles()) present += g.modes.count(m) ? 1 : 0;
    if (present < 2) continue;
    const auto& [name, split, backend, config, planner, variant] = key;
    json row = {{"name", name}, {"split", split},     {"backend", backend},
                {"config", config}, {"planner", planner}, {"variant", variant}};
    json modes = json::object();
    for (const char* m : Titles()) {
      const auto it = g.modes.find(m);
      if (it == g.modes.end()) {
        modes[m] = nullptr;
        continue;
      }
      int solved = 0;
      std::vector<double> samples, wall;
      for (const RunRecord* r : it->second)
        if (r->solved) {
          ++solved;
          samples.push_back(static_cast<double>(r->td_samples));
          wall.push_back(r->wall_seconds);
        }
      const int runs = static_cast<int>(it->second.size());
      const WilsonInterval ci = Wilson95(solved, runs);
      const auto count = [](const std::map<std::string, int>& c, const char* key) {
        const auto found = c.find(key);
        return found == c.end() ? 0 : found->second;
      };
      modes[m] = {{"runs", runs},
                  {"errors", count(g.errors, m)},
                  {"duplicates", count(g.duplicates, m)},
                  {"solved", solved},
                  {"rate", runs ? static_cast<double>(solved) / runs : NAN},
                  {"ci95", {ci.lo, ci.hi}},
                  {"samples_median", Median(samples)},
                  {"wall_median", Median(wall)}};
    }
    row["modes"] = modes;
    // "both" against each other mode, run by run: what adding the other half gains.
    json paired = json::object();
    const auto both = g.solved.find("both");
    for (const char* other : Titles()) {
      if (std::string(other) == "both") continue;
      int pairs = 0, gained = 0, lost = 0;
      const auto o = g.solved.find(other);
      if (both != g.solved.end() && o != g.solved.end())
        for (const auto& [run, solved_both] : both->second) {
          const auto match = o->second.find(run);
          if (match == o->second.end()) continue;
          ++pairs;
          gained += solved_both && !match->second;
          lost += !solved_both && match->second;
        }
      paired[other] = {{"pairs", pairs}, {"gained", gained}, {"lost", lost}};
    }
    row["paired"] = paired;
    rows.push_back(std::move(row));
  }
  return rows;
}

void PrintAblation(std::ostream& out, const std::vector<json>& rows) {
  for (const auto& row : rows) {
    out << "ablation " << row["name"].get<std::string>();
    if (row["split"] != "-") out << " " << row["split"].get<std::string>();
    out << ", " << row["backend"].get<std::string>() << ", " << row["config"].get<std::string>() << ", "
        << row["planner"].get<std::string>();
    if (row["variant"] != "-") out << ", " << row["variant"].get<std::string>();
    out << ":";
    const char* sep = " ";
    for (const char* m : Titles())
      if (!row["modes"][m].is_null()) {
        out << sep << m << " " << ModeCell(row["modes"][m]);
        sep = ", ";
      }
    out << "; both vs";
    sep = " ";
    for (const char* m : Titles())
      if (std::string(m) != "both" && !row["modes"][m].is_null()) {
        out << sep << m << " " << PairCell(row, m);
        sep = ", ";
      }
    out << " runs (gained, lost)\n";
    for (const char* m : Titles()) {
      const json& mode = row["modes"][m];
      if (mode.is_null()) continue;
      if (mode["errors"].get<int>() > 0)
        out << "    " << m << ": " << mode["errors"].get<int>() << " runs failed with an error (left out)\n";
      if (mode["duplicates"].get<int>() > 0)
        out << "    " << m << ": " << mode["duplicates"].get<int>()
            << " records repeat a run already counted (the first is kept)\n";
    }
  }
}

std::string AblationMarkdown(const std::vector<json>& rows) {
  std::ostringstream o;
  o << "| family or scene | split | backend | config | planner | model only | model + refit | model + TD | "
       "learning only | both | both vs model only | both vs model + refit | both vs model + TD | both vs learning "
       "only | TD samples / wall (median, solved runs): model only; model + refit; model + TD; learning only; both |\n"
    << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& row : rows) {
    const json& m = row["modes"];
    o << "| " << row["name"].get<std::string>() << " | " << row["split"].get<std::string>() << " | "
      << row["backend"].get<std::string>() << " | " << row["config"].get<std::string>() << " | "
      << row["planner"].get<std::string>() << (row["variant"] != "-" ? " " + row["variant"].get<std::string>() : "")
      << " |";
    for (const char* mode : Titles()) o << " " << ModeCell(m[mode]) << " |";
    for (const char* mode : Titles())
      if (std::string(mode) != "both") o << " " << PairCell(row, mode) << " |";
    const char* sep = " ";
    for (const char* mode : Titles()) {
      o << sep << CostCell(m[mode]);
      sep = "; ";
    }
    o << " |\n";
  }
  return o.str();
}

}  // namespace anticipate::experiment
