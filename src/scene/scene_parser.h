// Scene file -> SceneSpec: parse, apply --set overrides, fill defaults, validate, scale.
#pragma once

#include <string>
#include <vector>

#include "scene/scene_spec.h"

namespace shearbox::scene {

// "--set /json/pointer=value": the value is parsed as JSON, else taken as a string; a missing
// object member along the pointer is created.
struct Override {
  std::string pointer;
  std::string value;
};
// Splits "POINTER=VALUE" at the first '='; throws SceneError naming the text if malformed.
Override parse_override(const std::string& text);

// Parses JSON text. Malformed JSON gives one SceneIssue "line L, column C: ...". Overrides are
// applied to the JSON document before validation. Throws SceneError with every issue found.
// The result has the scale applied (scale.alpha == 1) and defaults filled in.
SceneSpec parse_scene(const std::string& json_text, const std::vector<Override>& overrides = {});

// Reads the file (an unreadable file is a SceneError naming the path), then parse_scene.
SceneSpec load_scene(const std::string& path, const std::vector<Override>& overrides = {});

// The resolved scene as JSON text in the scene schema (defaults filled, scale applied, alpha 1):
// parse_scene(print_scene(s)) == s.
std::string print_scene(const SceneSpec& scene);

// A stable 64-bit hash (FNV-1a) of print_scene(scene), for provenance.
std::string scene_hash(const SceneSpec& scene);

}  // namespace shearbox::scene
