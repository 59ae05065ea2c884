#pragma once
// Loads a scene file (YAML; schema in scenes/README.md) into a SceneSpec and
// compiles it. A bad file throws a SceneError whose message names the file, the line,
// the field and the value: "file:line: field: problem".
#include <memory>
#include <string>

#include "scenes/scene.h"
#include "scenes/scene_spec.h"

namespace anticipate::scenes {

std::shared_ptr<const Scene> LoadScene(const std::string& path);
// The text of a scene file: a regular file of at most SceneLimits::kFileBytes
// (scenes/validate.h); anything else throws a SceneError naming the path.
std::string ReadSceneFile(const std::string& path);
// `origin` names the text in messages (a file name, or "<inline>").
std::shared_ptr<const Scene> LoadSceneFromString(const std::string& text, const std::string& origin = "<inline>");

// The spec of a scene file, checked as LoadScene checks it (same messages).
SceneSpec LoadSceneSpecFromString(const std::string& text, const std::string& origin = "<inline>");

// A scene file (our schema) that loads back to an identical spec: every number in the
// shortest form that reads back exactly, every location's invariant and the final set
// written out as boxes, and only the learner settings that differ from the presets.
// `spec` must be valid (Validate(spec) empty); names and indices are looked up with
// .at(), so an invalid one may throw std::out_of_range.
std::string WriteSceneYaml(const SceneSpec& spec);

}  // namespace anticipate::scenes
