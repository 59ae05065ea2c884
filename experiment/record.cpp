#include "experiment/record.h"

#include <filesystem>
#include <fstream>
#include <system_error>
#include <sstream>
#include <stdexcept>

using nlohmann::json;

namespace anticipate::experiment {

json ToJson(const RunSpec& s) {
  json overrides = json::array();
  for (const auto& [name, value] : s.overrides) overrides.push_back({name, value});
  return {{"scene", s.scene}, {"backend", s.backend}, {"config", s.config}, {"overrides", overrides},
          {"seed", s.seed},   {"variant", s.variant}};
}

RunSpec RunSpecFromJson(const json& j) {
  RunSpec s;
  s.scene = j.at("scene").get<std::string>();
  s.backend = j.at("backend").get<std::string>();
  s.config = j.at("config").get<std::string>();
  for (const auto& o : j.at("overrides")) s.overrides.emplace_back(o.at(0).get<std::string>(), o.at(1).get<std::string>());
  s.seed = j.at("seed").get<std::uint64_t>();
  s.variant = j.at("variant").get<std::string>();
  return s;
}

json ToJson(const RunRecord& r) {
  json j = {{"index", r.index},
            {"spec", ToJson(r.spec)},
            {"scene_name", r.scene_name},
            {"planner", r.planner},
            {"solved", r.solved},
            {"status", r.status},
            {"iterations", r.iterations},
            {"steps", r.steps},
            {"physics_steps", r.physics_steps},
            {"td_samples", r.td_samples},
            {"sim_seconds", r.sim_seconds},
            {"trace_hash", r.trace_hash},
            {"first_sequence", r.first_sequence},
            {"sequence", r.sequence},
            {"config", r.config},
            {"wall_seconds", r.wall_seconds},
            {"started", r.started},
            {"finished", r.finished},
            {"peak_rss_mb", r.peak_rss_mb},
            {"worker", r.worker},
            {"rank", r.rank},
            {"host", r.host}};
  if (!r.error.empty()) j["error"] = r.error;
  if (!r.family.empty())
    j["family"] = {{"name", r.family}, {"split", r.split}, {"instance", r.instance}, {"route_class", r.route_class},
                   {"feasible", r.feasible}, {"feasibility", r.feasibility}};
  return j;
}

RunRecord RunRecordFromJson(const json& j) {
  RunRecord r;
  r.index = j.at("index").get<int>();
  r.spec = RunSpecFromJson(j.at("spec"));
  r.scene_name = j.at("scene_name").get<std::string>();
  r.planner = j.at("planner").get<std::string>();
  r.solved = j.at("solved").get<bool>();
  r.status = j.at("status").get<std::string>();
  if (j.contains("error")) r.error = j.at("error").get<std::string>();
  r.iterations = j.at("iterations").get<int>();
  r.steps = j.at("steps").get<long>();
  r.physics_steps = j.at("physics_steps").get<long>();
  r.td_samples = j.value("td_samples", 0L);  // absent in records written before it
  r.sim_seconds = j.at("sim_seconds").get<double>();
  r.trace_hash = j.at("trace_hash").get<std::string>();
  r.first_sequence = j.at("first_sequence").get<std::vector<std::string>>();
  r.sequence = j.at("sequence").get<std::vector<std::string>>();
  r.config = j.at("config");
  r.wall_seconds = j.at("wall_seconds").get<double>();
  r.started = j.at("started").get<double>();
  r.finished = j.at("finished").get<double>();
  r.peak_rss_mb = j.at("peak_rss_mb").get<double>();
  r.worker = j.at("worker").get<int>();
  r.rank = j.value("rank", 0);  // records from before MPI have neither
  r.host = j.value("host", std::string());
  if (j.contains("family")) {
    const json& f = j.at("family");
    r.family = f.at("name").get<std::string>();
    r.split = f.at("split").get<std::string>();
    r.instance = f.at("instance").get<int>();
    r.route_class = f.at("route_class").get<std::string>();
    r.feasible = f.at("feasible").get<bool>();
    r.feasibility = f.at("feasibility").get<std::string>();
  }
  return r;
}

std::string LayoutFreeText(const RunRecord& r) {
  json j = ToJson(r);
  for (const char* key : {"wall_seconds", "started", "finished", "peak_rss_mb", "worker", "rank", "host"}) j.erase(key);
  return j.dump();
}

std::string SpecKey(const RunSpec& spec) { return ToJson(spec).dump(); }

std::vector<RunRecord> ReadRecords(const std::string& path, int* torn, std::size_t* valid_bytes) {
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (error) throw std::runtime_error(path + ": cannot read the records file: " + error.message());
  if (std::filesystem::is_directory(status)) throw std::runtime_error(path + ": is a folder, not a records file");
  if (!std::filesystem::is_regular_file(status)) throw std::runtime_error(path + ": not a regular file");
  const auto size = std::filesystem::file_size(path, error);
  if (error) throw std::runtime_error(path + ": cannot read the records file: " + error.message());
  if (size > kRecordsFileBytes)
    throw std::runtime_error(path + ": larger than the limit of " + std::to_string(kRecordsFileBytes) + " bytes");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the records file");
  // At most the limit, should the file grow while it is read.
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  std::vector<RunRecord> out;
  if (torn) *torn = 0;
  if (valid_bytes) *valid_bytes = 0;
  std::size_t start = 0;
  int line = 0;
  while (start < text.size()) {
    ++line;
    const std::size_t end = text.find('\n', start);
    const bool last = end == std::string::npos;
    const std::string body = text.substr(start, last ? std::string::npos : end - start);
    start = last ? text.size() : end + 1;
    if (body.empty()) continue;
    if (last) {  // no newline: the writer was killed mid-line; the run is done again
      if (torn) ++*torn;
      break;
    }
    if (valid_bytes) *valid_bytes = start;
    try {
      out.push_back(RunRecordFromJson(json::parse(body)));
    } catch (const std::exception& e) {
      throw std::runtime_error(path + ":" + std::to_string(line) + ": not a run record: " + e.what());
    }
  }
  return out;
}

}  // namespace anticipate::experiment
