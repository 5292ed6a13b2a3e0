// VTK files for ParaView (legacy POLYDATA, ASCII): one set per record, and DIR/vtk/run.pvd
// listing them with their times.
//   particles_N.vtk  every sphere as a vertex: radius, body_id, velocity (of the sphere centre)
//   walls_N.vtk      the finite panels as quadrilaterals (infinite planes are not drawn)
//   contacts_N.vtk   (with contacts) every contact in force as a line between the sphere centres
//                    (or to the wall), normal_force as cell data: the force chains
// In ParaView: Glyph the particles with Sphere, scale by radius (scale factor 2 for diameter).
#pragma once

#include <string>
#include <vector>

#include "core/engine.h"
#include "protocol/world_builder.h"

namespace shearbox::report {

class VtkWriter {
 public:
  VtkWriter(const std::string& directory, const protocol::WorldDefinition& built, bool contacts);
  void write(const protocol::Engine& engine);

 private:
  std::string directory_;
  const protocol::WorldDefinition& built_;
  bool contacts_;
  std::vector<double> times_;
  std::vector<protocol::SphereView> spheres_;
  std::vector<protocol::ContactView> contact_views_;
};

}  // namespace shearbox::report
