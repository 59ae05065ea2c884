// libFuzzer target: the files `anticipate render DIR` reads from a run folder, by
// the readers render calls (app/run_files.h). Input starting with '{' is a
// summary.json; anything else is a trajectory.csv for the paper_arm2dof scene. The
// documented errors (std::runtime_error "origin:line:column: field: message") are
// expected; anything else, a crash, a leak or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "app/run_files.h"
#include "scenes/embedded_scenes.h"
#include "scenes/scene_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace anticipate;
  static const auto scene = scenes::LoadSceneFromString(scenes::EmbeddedSceneText("paper_arm2dof"), "paper_arm2dof");
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    if (!text.empty() && text[0] == '{') {
      (void)app::ParseSummaryScene(text, "summary.json");
    } else {
      (void)app::ParseTrajectory(text, "trajectory.csv", scene->automaton);
    }
  } catch (const std::runtime_error&) {
  }
  return 0;
}
