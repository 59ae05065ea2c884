#include "app/run_files.h"

#include <nlohmann/json.hpp>
#include <sys/stat.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace anticipate::app {
namespace {

// A cell as a message shows it: printable ASCII, at most 40 characters.
std::string Shown(std::string_view text) {
  std::string out;
  for (char c : text.substr(0, 40)) out += (c >= 0x20 && c < 0x7f) ? c : '?';
  return text.size() > 40 ? out + "..." : out;
}

[[noreturn]] void Fail(const std::string& origin, std::size_t line, std::size_t column, const std::string& field,
                       const std::string& message) {
  throw std::runtime_error(origin + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + field + ": " +
                           message);
}

// The whole cell as a finite double (decimal, as `solve` writes it; no spaces).
bool ReadFinite(std::string_view cell, double& out) {
  if (cell.empty()) return false;
  const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), out);
  return error == std::errc() && end == cell.data() + cell.size() && std::isfinite(out);
}

}  // namespace

std::vector<sim::TrajectoryPoint> ParseTrajectory(const std::string& text, const std::string& origin,
                                                  const sim::HybridAutomaton& ha) {
  const int n = ha.StateDimension(), m = ha.InputDimension();
  std::string header = "t,location";
  for (const auto& v : ha.variables) header += "," + v.name;
  for (const auto& u : ha.inputs) header += "," + u.name;
  std::vector<std::string> fields = {"t", "location"};
  for (const auto& v : ha.variables) fields.push_back(v.name);
  for (const auto& u : ha.inputs) fields.push_back(u.name);

  std::vector<sim::TrajectoryPoint> points;
  std::size_t line_number = 0, at = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    const std::string_view line(text.data() + at, end - at);
    at = end + 1;
    ++line_number;
    if (line_number == 1) {
      if (line != header)
        Fail(origin, 1, 1, "header", "expected '" + Shown(header) + "' (the scene's variables and inputs), got '" +
                                         Shown(line) + "'");
      continue;
    }
    sim::TrajectoryPoint p{0, -1, sim::Vector(n), sim::Vector(m)};
    std::size_t start = 0;
    int k = 0;
    for (;; ++k) {
      std::size_t comma = line.find(',', start);
      const bool last = comma == std::string_view::npos;
      if (last) comma = line.size();
      const std::string_view cell = line.substr(start, comma - start);
      const std::size_t column = start + 1;
      if (k >= 2 + n + m)
        Fail(origin, line_number, column, "row", "more than the " + std::to_string(2 + n + m) + " fields of the header");
      if (k == 1) {
        p.location = ha.FindLocation(std::string(cell));
        if (p.location < 0) Fail(origin, line_number, column, "location", "unknown location '" + Shown(cell) + "'");
      } else {
        double v = 0;
        if (!ReadFinite(cell, v)) Fail(origin, line_number, column, fields[k], "not a finite number: '" + Shown(cell) + "'");
        if (k == 0) {
          if (v < 0 || v > kMaxTrajectorySeconds)
            Fail(origin, line_number, column, "t",
                 "time " + Shown(cell) + " s is outside [0, " + std::to_string(static_cast<long>(kMaxTrajectorySeconds)) + "]");
          if (!points.empty() && v < points.back().t)
            Fail(origin, line_number, column, "t", "time " + Shown(cell) + " s is before the previous row's");
          p.t = v;
        } else if (k < 2 + n) {
          p.x[k - 2] = v;
        } else {
          p.u[k - 2 - n] = v;
        }
      }
      if (last) break;
      start = comma + 1;
    }
    if (k + 1 != 2 + n + m)
      Fail(origin, line_number, line.size() + 1, "row",
           "expected " + std::to_string(2 + n + m) + " fields, got " + std::to_string(k + 1));
    points.push_back(std::move(p));
  }
  if (line_number == 0) Fail(origin, 1, 1, "header", "the file is empty");
  if (points.empty()) Fail(origin, 2, 1, "row", "no trajectory rows after the header");
  return points;
}

SummaryScene ParseSummaryScene(const std::string& text, const std::string& origin) {
  nlohmann::json summary;
  try {
    summary = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(origin + ": not JSON: " + e.what());
  }
  SummaryScene out;
  if (!summary.is_object() || !summary.contains("scene") || !summary["scene"].is_string() ||
      summary["scene"].get<std::string>().empty())
    throw std::runtime_error(origin + ": scene: expected the scene reference as a non-empty string");
  out.scene = summary["scene"].get<std::string>();
  if (summary.contains("scene_file")) {
    if (!summary["scene_file"].is_string())
      throw std::runtime_error(origin + ": scene_file: expected the scene file's absolute path as a string");
    out.scene_file = summary["scene_file"].get<std::string>();
  }
  return out;
}

std::string ReadRunFile(const std::string& path, std::size_t max_bytes) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) throw std::runtime_error(path + ": not a regular file");
  if (static_cast<std::size_t>(st.st_size) > max_bytes)
    throw std::runtime_error(path + ": " + std::to_string(st.st_size) + " bytes, more than the limit of " +
                             std::to_string(max_bytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.gcount() != static_cast<std::streamsize>(text.size())) throw std::runtime_error(path + ": cannot read");
  return text;
}

}  // namespace anticipate::app
