#include "report/output_writer.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace shearbox::report {

OutputWriter::OutputWriter(const std::string& directory, const scene::SceneSpec& scene,
                           const protocol::WorldDefinition& built, const OutputMark* resume)
    : directory_(directory), built_(built), terminal_(isatty(STDERR_FILENO) != 0) {
  // A new file, or the resumed run's file cut back to its mark.
  auto open = [&](const std::string& name, std::vector<std::string> columns) {
    const std::string path = directory + "/" + name;
    std::unique_ptr<CsvWriter> writer;
    if (resume) {
      const auto kept = std::find_if(resume->files.begin(), resume->files.end(),
                                     [&](const OutputMark::File& file) { return file.name == name; });
      if (kept == resume->files.end())
        throw std::runtime_error("cannot continue " + path + ": the checkpoint does not count it");
      writer = std::make_unique<CsvWriter>(path, columns, kept->bytes, kept->hash);
    } else {
      writer = std::make_unique<CsvWriter>(path, columns);
    }
    files_.emplace_back(name, writer.get());
    return writer;
  };
  if (resume) records_ = resume->records;
  const scene::Output& output = scene.output;
  if (scene.protocol.type == scene::ProtocolType::direct_shear)
    series_ = open("series.csv", series_columns());
  if (output.bodies)
    bodies_ = open("bodies.csv",
                   {"t", "id", "x", "y", "z", "qw", "qx", "qy", "qz", "vx", "vy", "vz", "wx", "wy", "wz"});
  if (output.walls) walls_ = open("walls.csv", {"t", "wall", "fx", "fy", "fz"});
}

const std::vector<std::string>& series_columns() {
  static const std::vector<std::string> columns{
      "t", "stage", "shear_displacement", "x_star", "plate_z", "z_star", "F_N", "F_S", "mu_b", "contacts",
      "max_overlap_ratio", "kinetic_energy", "F_S_upper_x_minus", "F_S_upper_x_plus", "F_S_upper_y", "F_S_plate",
      "F_S_upper_flange", "plate_force_z", "bottom_force_z", "lower_box_force_x"};
  return columns;
}

OutputMark OutputWriter::mark() {
  OutputMark mark;
  mark.records = records_;
  for (const auto& [name, writer] : files_) {
    writer->sync();
    mark.files.push_back({name, writer->bytes(), writer->hash()});
  }
  return mark;
}

void OutputWriter::enable_vtk(bool contacts, int every) {
  vtk_ = std::make_unique<VtkWriter>(directory_, built_, contacts);
  vtk_every_ = std::max(1, every);
}

void OutputWriter::record(const protocol::Engine& engine) {
  const double t = engine.time();
  if (vtk_ && records_ % vtk_every_ == 0) vtk_->write(engine);
  ++records_;
  if (bodies_) {
    // Positions and orientations in the scene's terms: the template origin and frame.
    const protocol::BodyStateView view = engine.bodies();
    for (std::size_t b = 0; b < view.position.size(); ++b) {
      const auto pose = protocol::template_pose(built_.bodies[b], view.position[b], view.orientation[b]);
      bodies_->cell(t).cell(static_cast<std::int64_t>(b));
      for (int i = 0; i < 3; ++i) bodies_->cell(pose.position[i]);
      bodies_->cell(pose.orientation.w()).cell(pose.orientation.x()).cell(pose.orientation.y()).cell(pose.orientation.z());
      for (int i = 0; i < 3; ++i) bodies_->cell(view.velocity[b][i]);
      for (int i = 0; i < 3; ++i) bodies_->cell(view.angular_velocity[b][i]);
      bodies_->end_row();
    }
  }
  if (walls_) {
    for (std::size_t w = 0; w < built_.walls.size(); ++w) {
      const Eigen::Vector3d force = engine.wall_force(static_cast<int>(w));
      walls_->cell(t).cell(built_.walls[w].name).cell(force.x()).cell(force.y()).cell(force.z());
      walls_->end_row();
    }
  }
}

void OutputWriter::series(const protocol::ShearSeriesRecord& r) {
  shear_displacement_ = r.shear_displacement;
  if (!series_) return;
  series_->cell(r.time).cell(r.stage).cell(r.shear_displacement).cell(r.x_star).cell(r.plate_z).cell(r.z_star);
  series_->cell(r.normal_force).cell(r.shear_force).cell(r.mu_b).cell(r.contacts).cell(r.max_overlap_ratio);
  series_->cell(r.kinetic_energy);
  for (const double part : r.shear_force_parts) series_->cell(part);
  series_->cell(r.plate_force_z).cell(r.bottom_force_z).cell(r.lower_box_force_x);
  series_->end_row();
}

void OutputWriter::progress(const std::string& stage, double fraction_done, const protocol::Engine& engine) {
  if (!terminal_) return;
  const auto now = std::chrono::steady_clock::now();
  if (start_steps_ < 0 || stage != stage_) {
    if (start_steps_ >= 0) std::fprintf(stderr, "\n");
    stage_ = stage;
    start_steps_ = engine.steps_taken();
    start_ = now;
  }
  if (now - last_progress_ < std::chrono::milliseconds(250) && fraction_done < 1.0) return;
  last_progress_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double steps_per_s = elapsed > 0.0 ? static_cast<double>(engine.steps_taken() - start_steps_) / elapsed : 0.0;
  const double eta = fraction_done > 0.0 ? elapsed * (1.0 - fraction_done) / fraction_done : 0.0;
  std::fprintf(stderr, "\r%-8s %5.1f %%  t = %.4g s  shear displacement = %.4g m  %.0f steps/s  ETA %.0f s   ",
               stage.c_str(), 100.0 * fraction_done, engine.time(), shear_displacement_, steps_per_s, eta);
  std::fflush(stderr);
}

void OutputWriter::finish() {
  if (terminal_ && start_steps_ >= 0) std::fprintf(stderr, "\n");
}

}  // namespace shearbox::report
