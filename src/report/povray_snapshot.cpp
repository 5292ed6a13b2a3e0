#include "report/povray_snapshot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "protocol/direct_shear_setup.h"
#include "report/atomic_file.h"
#include "report/subprocess.h"

namespace shearbox::report {
namespace {

// POV-Ray is left-handed with y up: our (x, y, z) with z up is written as <x, z, y>.
std::string vector_text(const Eigen::Vector3d& v) { return fmt::format("<{:.6g}, {:.6g}, {:.6g}>", v.x(), v.z(), v.y()); }

// A colour per body that neighbours tell apart: hues spread by the golden angle, fixed
// saturation and value (HSV -> RGB).
Eigen::Vector3d body_colour(int body) {
  const double hue = std::fmod(0.618033988749895 * body, 1.0) * 6.0;
  const double s = 0.65, v = 0.95;
  const int sector = static_cast<int>(hue) % 6;
  const double f = hue - std::floor(hue);
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  switch (sector) {
    case 0: return {v, t, p};
    case 1: return {q, v, p};
    case 2: return {p, v, t};
    case 3: return {p, q, v};
    case 4: return {t, p, v};
    default: return {v, p, q};
  }
}

std::string scene_text(const std::vector<SnapshotSphere>& spheres, const std::vector<SnapshotPanel>& panels,
                       const SnapshotView& view) {
  Eigen::Vector3d low = Eigen::Vector3d::Constant(INFINITY), high = Eigen::Vector3d::Constant(-INFINITY);
  auto include = [&low, &high](const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
    low = low.cwiseMin(from);
    high = high.cwiseMax(to);
  };
  for (const SnapshotPanel& panel : panels)
    for (const Eigen::Vector3d& corner : panel.corners) include(corner, corner);
  for (const SnapshotSphere& s : spheres)
    include(s.centre - Eigen::Vector3d::Constant(s.radius), s.centre + Eigen::Vector3d::Constant(s.radius));
  if (!low.allFinite()) low = high = Eigen::Vector3d::Zero();
  const Eigen::Vector3d centre = 0.5 * (low + high);
  const double extent = std::max((high - low).norm(), 1e-9);
  const Eigen::Vector3d camera = centre + 1.15 * extent * view.view_direction.normalized();
  const double edge = 0.002 * extent;

  std::string text = "// Written by shearbox (report/povray_snapshot.cpp): the packing, spheres coloured by body.\n";
  text += "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\nbackground { color rgb <1, 1, 1> }\n";
  text += fmt::format("camera {{ location {} look_at {} right x*{}/{} angle 40 }}\n", vector_text(camera),
                      vector_text(centre), view.width, view.height);
  text += fmt::format("light_source {{ {} color rgb <1, 1, 1> }}\n",
                      vector_text(centre + extent * Eigen::Vector3d(1.0, -1.5, 3.0)));
  text += fmt::format("light_source {{ {} color rgb <0.4, 0.4, 0.4> shadowless }}\n", vector_text(camera));
  for (const SnapshotSphere& s : spheres) {
    const Eigen::Vector3d c = body_colour(s.body);
    text += fmt::format("sphere {{ {}, {:.6g} pigment {{ color rgb <{:.3f}, {:.3f}, {:.3f}> }} finish {{ phong 0.3 }} }}\n",
                        vector_text(s.centre), s.radius, c.x(), c.y(), c.z());
  }
  for (const SnapshotPanel& panel : panels) {
    text += "polygon { 5";
    for (int i = 0; i <= 4; ++i) text += ", " + vector_text(panel.corners[i % 4]);
    text += " pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }\n";
    for (int i = 0; i < 4; ++i)
      text += fmt::format("cylinder {{ {}, {}, {:.6g} pigment {{ color rgb <0.15, 0.15, 0.2> }} no_shadow }}\n",
                          vector_text(panel.corners[i]), vector_text(panel.corners[(i + 1) % 4]), edge);
  }
  return text;
}

}  // namespace

void write_povray_snapshot(const std::filesystem::path& png_path, const std::vector<SnapshotSphere>& spheres,
                           const std::vector<SnapshotPanel>& panels, const SnapshotView& view) {
  std::filesystem::path pov_path = png_path;
  pov_path.replace_extension(".pov");
  write_file_atomically(pov_path.string(), scene_text(spheres, panels, view));
  std::filesystem::path log_path = png_path;
  log_path.replace_extension(".povray.log");
  ProcessOptions options;
  options.stdout_path = "/dev/null";
  options.stderr_path = log_path;
  // Quick settings: no anti-aliasing, no display, one render thread (quality 9: transmission needs it).
  const ProcessResult result = run_process({"povray", "+I" + pov_path.string(), "+O" + png_path.string(), "+FN",
                                            fmt::format("+W{}", view.width), fmt::format("+H{}", view.height), "+Q9",
                                            "-A", "-D", "+WT1", "-GA"},
                                           options);
  if (result.exit_code != 0 || !std::filesystem::exists(png_path))
    throw std::runtime_error(fmt::format("povray failed on {} (exit {}); its messages are in {}", pov_path.string(),
                                         result.exit_code, log_path.string()));
  std::filesystem::remove(log_path);
}

void write_packing_snapshot(const std::filesystem::path& png_path, const scene::SceneSpec& scene,
                            const scene::PackingState& state, const SnapshotView& view) {
  const protocol::DirectShearWorld world = protocol::build_direct_shear_world(scene, &state);
  std::vector<SnapshotSphere> spheres;
  const auto& bodies = world.built.bodies;
  for (std::size_t b = 0; b < bodies.size(); ++b)
    for (std::size_t s = 0; s < bodies[b].sphere_count(); ++s)
      spheres.push_back({bodies[b].position + bodies[b].orientation * bodies[b].sphere_offset(s),
                         bodies[b].sphere_radius(s), static_cast<int>(b)});
  std::vector<SnapshotPanel> panels;
  const std::vector<protocol::WallDefinition>& walls = world.built.walls;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const protocol::WallDefinition& wall = walls[w];
    if (wall.shape != protocol::WallShape::panel) continue;
    if (wall.normal.y() > 0.5) continue;  // a y- side: the side the camera looks in from
    Eigen::Vector3d point = wall.point;
    if (static_cast<int>(w) == world.walls.plate) point.z() = state.plate_z;
    const Eigen::Vector3d u = wall.half_length_u * wall.axis_u;
    const Eigen::Vector3d v = wall.half_length_v * wall.normal.cross(wall.axis_u);
    panels.push_back({{point - u - v, point + u - v, point + u + v, point - u + v}});
  }
  write_povray_snapshot(png_path, spheres, panels, view);
}

}  // namespace shearbox::report
