#pragma once
// What the command line accepts wherever a scene goes: a scene file, or a family
// instance ("relocate2dof:test:3", scenes/families.h), or "chainN" (the generated chain
// of N locations, scenes/chain.h) or a shipped scene's name ("paper_arm2dof", compiled in:
// scenes/embedded_scenes.h) where no such file exists.
#include <memory>
#include <string>

#include "scenes/scene.h"

namespace anticipate::scenes {

// A family instance is generated and compiled (origin: the reference itself); any
// other text is a scene file path. Throws SceneError or std::invalid_argument naming
// what is wrong.
std::shared_ptr<const Scene> LoadSceneRef(const std::string& ref);

}  // namespace anticipate::scenes
