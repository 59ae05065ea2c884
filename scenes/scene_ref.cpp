#include "scenes/scene_ref.h"

#include "scenes/families.h"
#include "scenes/scene_loader.h"

namespace anticipate::scenes {

std::shared_ptr<const Scene> LoadSceneRef(const std::string& ref) {
  if (IsFamilyRef(ref)) return Compile(Generate(ParseFamilyRef(ref)).spec, ref);
  return LoadScene(ref);
}

}  // namespace anticipate::scenes
