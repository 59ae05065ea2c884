#pragma once
// A generated benchmark scene: a chain of n locations z1 ... zn along one axis; the
// transition z_i -> z_{i+1} is enabled at x = i, and the task runs from x = 0 in z1 to
// x = n - 0.5 in zn. Its SGA is a chain too, so cost grows with n alone.
#include <string>

namespace anticipate::scenes {

// The scene file text (YAML) for n >= 2 locations. Throws std::invalid_argument otherwise.
std::string ChainSceneText(int locations);

}  // namespace anticipate::scenes
