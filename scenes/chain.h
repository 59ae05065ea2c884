#pragma once
// A generated benchmark scene: a chain of n locations z1 ... zn along one axis; the
// transition z_i -> z_{i+1} is enabled at x = i, and the task runs from x = 0 in z1 to
// x = n - 0.5 in zn. Its SGA is a chain too, so cost grows with n alone.
#include "scenes/scene_spec.h"

namespace anticipate::scenes {

// The spec for 2 <= n <= 1000 locations, with the two learner presets. Throws
// std::invalid_argument otherwise. Compile(ChainSceneSpec(n), "chainN") gives the scene;
// WriteSceneYaml(ChainSceneSpec(n)) its file.
SceneSpec ChainSceneSpec(int locations);

}  // namespace anticipate::scenes
