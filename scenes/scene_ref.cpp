#include "scenes/scene_ref.h"

#include <filesystem>

#include "scenes/chain.h"
#include "scenes/families.h"
#include "scenes/scene_loader.h"

namespace anticipate::scenes {

std::shared_ptr<const Scene> LoadSceneRef(const std::string& ref) {
  if (IsFamilyRef(ref)) return Compile(Generate(ParseFamilyRef(ref)).spec, ref);
  // "chainN": the plain generated chain of N locations (anticipate chain N).
  if (ref.size() > 5 && ref.size() <= 11 && ref.rfind("chain", 0) == 0 && ref.find_first_not_of("0123456789", 5) == std::string::npos &&
      !std::filesystem::exists(ref))
    return Compile(ChainSceneSpec(std::stoi(ref.substr(5))), ref);
  return LoadScene(ref);
}

}  // namespace anticipate::scenes
