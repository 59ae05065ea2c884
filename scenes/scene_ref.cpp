#include "scenes/scene_ref.h"

#include <algorithm>
#include <filesystem>

#include "scenes/chain.h"
#include "scenes/embedded_scenes.h"
#include "scenes/families.h"
#include "scenes/scene_error.h"
#include "scenes/scene_loader.h"
#include "scenes/yaml_field.h"
#include "sim/names.h"

namespace anticipate::scenes {

std::shared_ptr<const Scene> LoadSceneRef(const std::string& ref) {
  if (IsFamilyRef(ref)) return Compile(Generate(ParseFamilyRef(ref)).spec, ref);
  std::error_code error;
  if (std::filesystem::exists(ref, error) || error) return LoadScene(ref);  // an unreadable path: its own message
  // "chainN": the plain generated chain of N locations (anticipate chain N).
  if (ref.size() > 5 && ref.size() <= 11 && ref.rfind("chain", 0) == 0 && ref.find_first_not_of("0123456789", 5) == std::string::npos)
    return Compile(ChainSceneSpec(std::stoi(ref.substr(5))), ref);
  // A shipped scene by name ("paper_arm2dof"), as Python's load_scene takes it: the
  // text compiled in at build time, so that README commands run from any folder.
  const std::vector<std::string> shipped = EmbeddedSceneNames();
  if (std::ranges::find(shipped, ref) != shipped.end()) return LoadSceneFromString(EmbeddedSceneText(ref), ref);
  // NAME:... or NAME(...) with a NAME that is no family: say so (with the nearest
  // family), rather than that no such file exists.
  const std::string head = ref.substr(0, ref.find_first_of(":("));
  if (head.size() != ref.size() && head.find('/') == std::string::npos && !head.empty()) FindFamily(head);
  // Nearest among the shipped names, also for a path to one ("scenes/paper_arm2dof.yml").
  const std::string stem = std::filesystem::path(ref).stem().string();
  std::string hint = sim::DidYouMean(ref, shipped);
  if (hint.empty() && stem != ref) hint = sim::DidYouMean(stem, shipped);
  std::string list;
  for (const auto& name : shipped) list += (list.empty() ? "" : ", ") + name;
  throw SceneError(Printable(ref + ": cannot open the scene file: no such file" + hint + " (a scene is a file, a shipped scene: " + list +
                             ", a family instance NAME:SPLIT:K (anticipate family list) or chainN)"));
}

}  // namespace anticipate::scenes
