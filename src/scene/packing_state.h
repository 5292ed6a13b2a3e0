// A packing handed from one run to another (--save-state / --from-state): the bodies in the
// scene's body schema (template frame, so any backend can read them), the plate, and optionally
// the exact state of the engine that wrote it, so the same engine continues bit for bit.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene_spec.h"

namespace shearbox::scene {

// Exact engine state in the engine's own frames: body (principal) frames, forces of the last
// step, and the tangential springs of the contacts.
struct ExactEngineState {
  std::string backend;
  double time = 0.0;  // s
  std::int64_t steps = 0;
  std::vector<Vec3> position;          // m, centres of mass
  std::vector<Quat> orientation;       // body -> space (w, x, y, z)
  std::vector<Vec3> velocity;          // m/s
  std::vector<Vec3> angular_velocity;  // rad/s, as the engine integrates it (DEM: body frame for clumps)
  std::vector<Vec3> force;             // N
  std::vector<Vec3> torque;            // N m
  struct Spring {
    std::int64_t sphere = 0;
    std::int64_t other = 0;  // sphere index, or wall index when with_wall
    bool with_wall = false;
    Vec3 spring{0.0, 0.0, 0.0};  // m
    bool operator==(const Spring&) const = default;
  };
  std::vector<Spring> springs;
  // The neighbour lists' last build (DEM): which contacts are candidates depends on when the
  // lists were built (a panel's rim is not a distance bound), so an exact restart rebuilds them
  // from the same positions and sizes. Absent in older files: the lists are built anew.
  struct NeighbourBuild {
    double size_scale = 1.0;                // of the particles at the build
    std::vector<Vec3> sphere_position;      // m, at the build
    std::vector<Vec3> wall_point;           // m, at the build
    std::int64_t builds = 0;                // count so far (summary's neighbour_rebuilds)
    bool operator==(const NeighbourBuild&) const = default;
  };
  std::optional<NeighbourBuild> neighbour_build;
  bool operator==(const ExactEngineState&) const = default;
};

struct PackingState {
  std::string scene_hash;  // of the scene that made it (information; not enforced)
  // packing_identity of the scene that made it (empty in files of older shearbox versions)
  std::string packing_identity;
  std::vector<Body> bodies;
  double plate_z = 0.0;         // m
  double plate_velocity = 0.0;  // m/s
  std::optional<ExactEngineState> engine;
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
