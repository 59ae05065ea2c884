// libFuzzer target: scene text -> the loader, validation and Compile (what `check`
// does). A SceneError is the documented outcome for a bad file and must name the
// origin; any other exception, a crash, a leak or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <string>

#include "scenes/scene_error.h"
#include "scenes/scene_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    anticipate::scenes::LoadSceneFromString(text, "fuzz.yaml");
  } catch (const anticipate::scenes::SceneError& e) {
    const std::string message = e.what();
    // "fuzz.yaml:LINE: field: problem" (or "fuzz.yaml: ..." for whole-file errors),
    // printable on one line.
    if (message.rfind("fuzz.yaml:", 0) != 0 || message.find('\0') != std::string::npos ||
        message.find('\n') != std::string::npos) {
      std::fprintf(stderr, "badly formed loader message: %s\n", message.c_str());
      std::abort();
    }
  }
  return 0;
}
