#pragma once
// Numbers in scene messages, as the loader has always printed them (internal to scenes/).
#include <string>

#include "sim/polytope.h"

namespace anticipate::scenes {

std::string Str(double v);              // 6 significant digits: "0.3", "1e+30"
std::string Str(const sim::Vector& v);  // "(1.5, 0)"

}  // namespace anticipate::scenes
