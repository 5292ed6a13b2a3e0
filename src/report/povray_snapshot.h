// A picture of a packing, like the paper's Fig. 3: the spheres coloured by body inside the box,
// whose panels are drawn translucent with dark edges. Rendered by POV-Ray (Debian's povray) from
// a scene file written beside the PNG (NAME.pov), at quick settings.
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <vector>

#include "scene/packing_state.h"
#include "scene/scene_spec.h"

namespace shearbox::report {

struct SnapshotSphere {
  Eigen::Vector3d centre;  // m
  double radius;           // m
  int body;                // the colour follows the body
};

// A rectangle given by its four corners in order around it, m.
struct SnapshotPanel {
  std::array<Eigen::Vector3d, 4> corners;
};

struct SnapshotView {
  int width = 640, height = 480;  // pixels
  // Direction from the centre of the panels' bounding box towards the camera (any length).
  Eigen::Vector3d view_direction = Eigen::Vector3d(1.3, -2.0, 1.1);
};

// Writes png_path and the POV-Ray scene beside it (same name, .pov); throws std::runtime_error
// naming povray if it is missing or fails.
void write_povray_snapshot(const std::filesystem::path& png_path, const std::vector<SnapshotSphere>& spheres,
                           const std::vector<SnapshotPanel>& panels, const SnapshotView& view = {});

// The packing of a state file (--save-state) in the scene's shear box, with the plate where the
// state has it. The box's y- side panels are left out so the grains can be seen.
void write_packing_snapshot(const std::filesystem::path& png_path, const scene::SceneSpec& scene,
                            const scene::PackingState& state, const SnapshotView& view = {});

}  // namespace shearbox::report
