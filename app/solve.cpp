// `anticipate solve`.
#include <iostream>

#include "app/commands.h"

namespace anticipate::app {
int RunSolve(const std::vector<std::string>&) {
  std::cerr << "anticipate solve: not built yet\n";
  return 1;
}
}  // namespace anticipate::app
