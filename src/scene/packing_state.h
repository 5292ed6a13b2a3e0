// A packing handed from one run to another (--save-state / --from-state): the bodies in the
// scene's body schema (template frame, so any backend can read them), the plate, and the state
// blob of the engine that wrote it (engine_state.h), so the same engine continues from its own
// state (bit for bit where it can: EngineCapabilities::exact_resume).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scene/engine_state.h"
#include "scene/scene_spec.h"

namespace shearbox::scene {

struct PackingState {
  std::string scene_hash;  // of the scene that made it (information; not enforced)
  // packing_identity of the scene that made it (empty in files of older shearbox versions)
  std::string packing_identity;
  std::vector<Body> bodies;
  double plate_z = 0.0;         // m
  double plate_velocity = 0.0;  // m/s
  std::optional<EngineState> engine;  // of the engine that wrote it
  bool operator==(const PackingState&) const = default;
};

// A hash of what shapes a packing: the particle populations, the clump templates and the shear
// box (resolved, so the scale is in). Materials, contact laws, the load and the numerics may
// differ between the scene that made a packing and one that shears it (another engine, the
// elementary trade-off settings); these may not.
std::string packing_identity(const SceneSpec& scene);
// Throws SceneError at "/packing_identity" of the state file `path` when `state` was made by a
// scene of another packing identity than `scene` (38 bodies in a 155-body scene).
void check_packing_identity(const PackingState& state, const SceneSpec& scene, const std::string& path);

std::string print_packing_state(const PackingState& state);
// Throws SceneError naming the pointer inside the state file (malformed JSON: line and column).
PackingState parse_packing_state(const std::string& json_text);
PackingState load_packing_state(const std::string& path);

}  // namespace shearbox::scene
