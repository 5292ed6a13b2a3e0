// Consistency of a scene across its blocks: references to materials and templates, the
// interactions of every pair of materials that can touch, what each protocol requires and
// refuses, the gap against the smallest sphere and whether the particles fit in their box.
#pragma once

#include "scene/json_reader.h"
#include "scene/scene_reader.h"
#include "scene/scene_spec.h"

namespace shearbox::scene {

// Checks the scene as read (unscaled: every check here is scale-invariant, and the messages quote
// the file's values). Fields that failed their own check hold their defaults; the checks that
// would only repeat such a failure skip them.
void validate_scene(const SceneSpec& scene, const ScenePointers& pointers, IssueList& issues);

// Largest solid volume fraction accepted by the fill estimate (about the densest sphere packing).
inline constexpr double kMaxSolidFraction = 0.74;

}  // namespace shearbox::scene
