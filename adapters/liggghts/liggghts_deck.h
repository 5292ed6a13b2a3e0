// The LIGGGHTS input deck of a direct shear: the scene's world written as a LIGGGHTS-PUBLIC 3.8
// script and the box's panels as ASCII STL meshes (docs/liggghts.md gives every mapping).
//
// The deck runs the protocol's stages itself, because LIGGGHTS runs as a separate process:
//   growth   (a pour) fix insert/pack puts the clumps at random, without overlap, into the pour
//            column; they fall for pour.duration and settle for growth.settle_time
//   loading  the plate (fix mesh/surface/stress/servo) is placed on the highest sphere and its
//            target force rises to P + W_P in steps over ramp_duration; then the stage runs in
//            record intervals until the protocol's steady-state test passes (after min_duration)
//            or max_duration is reached
//   shear    the lower box's six panels move at shear_velocity along +x (fix move/mesh)
// Each stage writes two record files, one row per output interval: the wall forces averaged over
// the interval (fix ave/time, every step) and the state at the record (plate height, kinetic
// energy, spheres in the box, ...). liggghts_results.h turns them into shearbox's outputs.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "protocol/direct_shear_setup.h"
#include "scene/scene_spec.h"

namespace shearbox::liggghts {

// The columns of a stage's state file (after the time step), in order.
inline const std::vector<std::string> kStateColumns = {
    "plate_z",         // m, the servo plate's height
    "kinetic_energy",  // J, translational kinetic energy of the bodies (compute ke/multisphere)
    "spheres",         // spheres in the simulation
    "spheres_in_box",  // spheres inside the box (the upper part up to the plate, the lower part as it moves)
    "contacts",        // sphere-sphere contacts (compute contact/atom, halved)
    "volume_above",    // sum of r^3 of the spheres above the shear plane (m^3), for W_M
    "volume_all",      // sum of r^3 of all spheres (m^3)
};

struct LiggghtsDeck {
  std::filesystem::path path;           // the deck, in the run folder
  std::int64_t steps_per_record = 0;    // output.interval / time step
  std::vector<std::string> wall_names;  // the walls in world order; force columns fx, fy, fz each
  std::int64_t shear_steps = 0;
  std::int64_t spheres_per_body = 0;    // of the particle template (one population, one template)
};

// The record files of a stage ("growth", "loading", "shear"), relative to the run folder.
std::string force_record_file(const std::string& stage);
std::string state_record_file(const std::string& stage);
inline constexpr const char* kLogFile = "liggghts.log";
inline constexpr const char* kDeckFile = "in.shearbox";

// Writes the deck and meshes/<wall>.stl into `directory`. `time_step` in s.
LiggghtsDeck write_liggghts_deck(const scene::SceneSpec& scene, const protocol::DirectShearWorld& world,
                                 double time_step, const std::filesystem::path& directory);

}  // namespace shearbox::liggghts
