// `shearbox run --backend liggghts`: the scene's direct shear on LIGGGHTS-PUBLIC, the only entry
// point the command knows (docs/liggghts.md). The deck and meshes are written into the run
// folder, LIGGGHTS runs there as a separate process, and its records become the same outputs as
// the other backends'.
#pragma once

#include <string>

#include "liggghts/liggghts_process.h"
#include "protocol/direct_shear_setup.h"
#include "scene/scene_spec.h"

namespace shearbox::liggghts {

// The run options that LIGGGHTS cannot honour, as the command received them.
struct RequestedFeatures {
  bool save_state = false;
  bool from_state = false;
  bool resume = false;
  bool checkpoints = false;
  bool vtk = false;
};

// The step LIGGGHTS runs at, s: the DEM's, core::chosen_time_step of the world's critical step
// (src/core/time_step.h), without building a DEM engine. Throws std::invalid_argument (exit 2)
// for a time_step above the limit that is not forced.
double liggghts_time_step(const scene::SceneSpec& scene, const protocol::WorldDefinition& world);

// Throws std::invalid_argument (exit 2) naming the option or JSON pointer and the reason when
// the scene or the options ask for what LIGGGHTS cannot do (a time step above the stability
// limit included); before anything is written.
void check_liggghts_request(const scene::SceneSpec& scene, const RequestedFeatures& features, const LaunchOptions& launch);

// Runs the scene in `out_directory` (prepared by the command). Throws LiggghtsFailure (exit 3).
void run_liggghts_direct_shear(const scene::SceneSpec& scene, const std::string& out_directory,
                               const LaunchOptions& launch);

}  // namespace shearbox::liggghts
