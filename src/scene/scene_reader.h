// JSON document -> SceneSpec, checking every field on its own: type, range, required keys,
// unknown keys. The values stay as in the file (unscaled); checks that relate several fields
// across blocks are in scene_validation.h.
#pragma once

#include <string>
#include <vector>

#include "scene/json_reader.h"
#include "scene/scene_spec.h"

namespace shearbox::scene {

// Where the parts of the scene that have no fixed pointer were found in the document.
struct ScenePointers {
  // One per particle population: "/particles" when the file gives one object, else "/particles/i".
  std::vector<std::string> populations;
};

SceneSpec read_scene(const Json& document, IssueList& issues, ScenePointers& pointers);

// One element of the scene's `bodies` list (state files reuse it).
Body read_body(const ValueReader& value);

// Spheres (units of D) of the pair template with overlap o: two of diameter 1 at x = -(1-o)/2
// and +(1-o)/2.
std::vector<TemplateSphere> pair_template_spheres(double overlap);

}  // namespace shearbox::scene
