#include "report/vtk_writer.h"

#include <fmt/format.h>

#include <filesystem>

#include "report/atomic_file.h"

namespace shearbox::report {
namespace {

void append_point(std::string& text, const Eigen::Vector3d& p) { text += fmt::format("{:.9g} {:.9g} {:.9g}\n", p.x(), p.y(), p.z()); }

std::string header(const std::string& title, double time) {
  return fmt::format("# vtk DataFile Version 3.0\nshearbox {} t = {:.9g} s\nASCII\nDATASET POLYDATA\n", title, time);
}

}  // namespace

VtkWriter::VtkWriter(const std::string& directory, const protocol::WorldDefinition& built, bool contacts)
    : directory_(directory + "/vtk"), built_(built), contacts_(contacts) {
  std::filesystem::create_directories(directory_);
}

void VtkWriter::write(const protocol::Engine& engine) {
  const std::size_t index = times_.size();
  const double time = engine.time();
  times_.push_back(time);
  const protocol::BodyStateView view = engine.bodies();

  spheres_.clear();
  engine.collect_spheres(spheres_);
  std::string text = header("particles", time);
  text += fmt::format("POINTS {} double\n", spheres_.size());
  for (const auto& s : spheres_) append_point(text, s.centre);
  text += fmt::format("VERTICES {} {}\n", spheres_.size(), 2 * spheres_.size());
  for (std::size_t i = 0; i < spheres_.size(); ++i) text += fmt::format("1 {}\n", i);
  text += fmt::format("POINT_DATA {}\nSCALARS radius double 1\nLOOKUP_TABLE default\n", spheres_.size());
  for (const auto& s : spheres_) text += fmt::format("{:.9g}\n", s.radius);
  text += "SCALARS body_id int 1\nLOOKUP_TABLE default\n";
  for (const auto& s : spheres_) text += fmt::format("{}\n", s.body);
  text += "VECTORS velocity double\n";
  for (const auto& s : spheres_) {
    const auto b = static_cast<std::size_t>(s.body);
    append_point(text, view.velocity[b] + view.angular_velocity[b].cross(s.centre - view.position[b]));
  }
  write_file_atomically(fmt::format("{}/particles_{:05}.vtk", directory_, index), text);

  std::vector<std::size_t> panels;
  for (std::size_t w = 0; w < built_.walls.size(); ++w)
    if (built_.walls[w].shape == protocol::WallShape::panel) panels.push_back(w);
  text = header("walls", time);
  text += fmt::format("POINTS {} double\n", 4 * panels.size());
  for (const std::size_t w : panels) {
    const auto& wall = built_.walls[w];
    const Eigen::Vector3d centre = engine.wall_point(static_cast<int>(w));
    const Eigen::Vector3d u = wall.half_length_u * wall.axis_u;
    const Eigen::Vector3d v = wall.half_length_v * wall.normal.cross(wall.axis_u);
    const Eigen::Vector3d corners[4] = {centre - u - v, centre + u - v, centre + u + v, centre - u + v};
    for (const Eigen::Vector3d& corner : corners) append_point(text, corner);
  }
  text += fmt::format("POLYGONS {} {}\n", panels.size(), 5 * panels.size());
  for (std::size_t i = 0; i < panels.size(); ++i)
    text += fmt::format("4 {} {} {} {}\n", 4 * i, 4 * i + 1, 4 * i + 2, 4 * i + 3);
  text += fmt::format("CELL_DATA {}\nSCALARS wall int 1\nLOOKUP_TABLE default\n", panels.size());
  for (const std::size_t w : panels) text += fmt::format("{}\n", w);
  write_file_atomically(fmt::format("{}/walls_{:05}.vtk", directory_, index), text);

  if (contacts_) {
    contact_views_.clear();
    engine.collect_contacts(contact_views_);
    text = header("contacts", time);
    text += fmt::format("POINTS {} double\n", 2 * contact_views_.size());
    for (const auto& c : contact_views_) {
      append_point(text, c.from);
      append_point(text, c.to);
    }
    text += fmt::format("LINES {} {}\n", contact_views_.size(), 3 * contact_views_.size());
    for (std::size_t i = 0; i < contact_views_.size(); ++i) text += fmt::format("2 {} {}\n", 2 * i, 2 * i + 1);
    text += fmt::format("CELL_DATA {}\nSCALARS normal_force double 1\nLOOKUP_TABLE default\n", contact_views_.size());
    for (const auto& c : contact_views_) text += fmt::format("{:.9g}\n", c.normal_force);
    write_file_atomically(fmt::format("{}/contacts_{:05}.vtk", directory_, index), text);
  }

  // The collection, rewritten whole each time so it always lists every file written.
  std::string collection = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (std::size_t i = 0; i < times_.size(); ++i) {
    collection += fmt::format("<DataSet timestep=\"{:.9g}\" part=\"0\" file=\"particles_{:05}.vtk\"/>\n", times_[i], i);
    collection += fmt::format("<DataSet timestep=\"{:.9g}\" part=\"1\" file=\"walls_{:05}.vtk\"/>\n", times_[i], i);
    if (contacts_)
      collection += fmt::format("<DataSet timestep=\"{:.9g}\" part=\"2\" file=\"contacts_{:05}.vtk\"/>\n", times_[i], i);
  }
  collection += "</Collection>\n</VTKFile>\n";
  write_file_atomically(directory_ + "/run.pvd", collection);
}

}  // namespace shearbox::report
