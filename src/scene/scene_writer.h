// Pieces of the scene schema printed on their own (state files reuse the body schema).
#pragma once

#include "scene/json_reader.h"
#include "scene/scene_spec.h"

namespace shearbox::scene {

// One body in the schema of the scene's `bodies` list.
Json body_json(const Body& body);

}  // namespace shearbox::scene
