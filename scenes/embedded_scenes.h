#pragma once
// The shipped scene files compiled into the library, so that the families built on
// the paper's scenes need no data files at run time and share one source of truth
// with scenes/*.yaml.
#include <string>
#include <vector>

namespace anticipate::scenes {

// The text of scenes/<name>.yaml as it was at build time; throws
// std::invalid_argument for a name that is not embedded.
const std::string& EmbeddedSceneText(const std::string& name);
// Their names (paper_arm2dof, ...), in file order.
std::vector<std::string> EmbeddedSceneNames();

}  // namespace anticipate::scenes
