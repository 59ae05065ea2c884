// libFuzzer target: the files `anticipate render DIR` reads from a run folder.
// Input starting with '{' is a summary.json (read as render reads it: the "scene"
// string); anything else is a trajectory.csv for the paper_arm2dof scene, read by
// app::ReadTrajectory from a file. The documented errors (nlohmann's json
// exceptions, std::runtime_error naming the line) are expected; anything else, a
// crash, a leak or a sanitizer report is a finding.
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include "app/frames.h"
#include "scenes/embedded_scenes.h"
#include "scenes/scene_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace anticipate;
  static const auto scene = scenes::LoadSceneFromString(scenes::EmbeddedSceneText("paper_arm2dof"), "paper_arm2dof");
  static const std::string path = "/tmp/anticipate_fuzz_run_files." + std::to_string(::getpid()) + ".csv";
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (!text.empty() && text[0] == '{') {
    try {
      const nlohmann::json summary = nlohmann::json::parse(text);
      (void)summary.at("scene").get<std::string>();
    } catch (const nlohmann::json::exception&) {
    }
    return 0;
  }
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
  }
  try {
    (void)app::ReadTrajectory(path, scene->automaton);
  } catch (const std::runtime_error&) {
  }
  std::remove(path.c_str());
  return 0;
}
