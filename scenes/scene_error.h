#pragma once
// The one error type of scene loading and compiling. Its message is
// "file:line: field: problem" for files and "<origin>: field: problem" for specs
// built in code.
#include <stdexcept>

namespace anticipate::scenes {

class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace anticipate::scenes
