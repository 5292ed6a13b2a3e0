// `shearbox clump`: the mass properties of the paper's pair of spheres, as JSON.
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

#include "cli/commands.h"
#include "clump/clump_template.h"

namespace shearbox::cli {
namespace {

struct ClumpOptions {
  double overlap = 0.0;       // fraction of D, in [0, 1)
  double diameter = 0.0;      // m, of each sphere of the pair
  double density = 0.0;       // kg/m^3
  double resolution = 20.0;   // voxels per smallest sphere diameter, >= 4
  std::string method = "voxel";  // voxel | exact
};

// "--overlap: must be in [0, 1) (got 1.5)"
[[noreturn]] void reject(const std::string& option, const std::string& requirement, double value) {
  std::ostringstream message;
  message << option << ": must be " << requirement << " (got " << value << ")";
  throw std::invalid_argument(message.str());
}

scene::MassPropertiesMethod validated_method(const ClumpOptions& options) {
  if (!(options.overlap >= 0.0 && options.overlap < 1.0)) reject("--overlap", "in [0, 1)", options.overlap);
  if (!(options.diameter > 0.0) || !std::isfinite(options.diameter)) reject("--diameter", "> 0", options.diameter);
  if (!(options.density > 0.0) || !std::isfinite(options.density)) reject("--density", "> 0", options.density);
  if (!(options.resolution >= 4.0) || !std::isfinite(options.resolution))
    reject("--resolution", ">= 4 voxels per sphere diameter", options.resolution);
  if (options.method == "voxel") return scene::MassPropertiesMethod::voxel;
  if (options.method == "exact") return scene::MassPropertiesMethod::exact;
  throw std::invalid_argument("--method: must be voxel or exact (got \"" + options.method + "\")");
}

nlohmann::json to_json(const Eigen::Vector3d& vector) { return {vector.x(), vector.y(), vector.z()}; }

void print_clump(const ClumpOptions& options) {
  const scene::MassPropertiesMethod method = validated_method(options);
  // Both spheres have diameter D: the smallest sphere diameter is D.
  const double voxel_size = options.diameter / options.resolution;
  const clump::ClumpShape shape = clump::make_clump_shape(clump::pair_template(options.overlap), options.diameter,
                                                          options.density, method, voxel_size);
  const clump::MassProperties& properties = shape.mass_properties;
  nlohmann::json axes_rows = nlohmann::json::array();
  for (int row = 0; row < 3; ++row) axes_rows.push_back(to_json(properties.principal_axes.row(row).transpose()));
  const nlohmann::json report = {
      {"method", options.method},
      {"voxel_size", method == scene::MassPropertiesMethod::voxel ? nlohmann::json(voxel_size) : nlohmann::json()},
      {"mass", properties.mass},
      {"volume", properties.volume},
      {"center_of_mass", to_json(properties.centre_of_mass)},
      {"principal_moments", to_json(properties.principal_moments)},
      {"principal_axes", axes_rows},
  };
  std::cout << report.dump(2) << '\n';
}

}  // namespace

void add_clump_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<ClumpOptions>();
  CLI::App* command = app.add_subcommand(
      "clump",
      "Mass properties of a pair of spheres of diameter D whose centres are (1 - overlap) D apart on x, "
      "centred on the origin; prints JSON (SI units; principal_axes as rows of the matrix whose columns "
      "are the principal axes)");
  command->add_option("--overlap", options->overlap, "Overlap as a fraction of D, in [0, 1)")->required();
  command->add_option("--diameter", options->diameter, "Sphere diameter D, m")->required();
  command->add_option("--density", options->density, "Density, kg/m^3")->required();
  command->add_option("--resolution", options->resolution, "Voxels per sphere diameter (voxel method), >= 4")
      ->capture_default_str();
  command->add_option("--method", options->method, "voxel (the paper's, default) or exact (closed form)")
      ->capture_default_str();
  command->callback([options, &exit_code] {
    print_clump(*options);
    exit_code = kExitOk;
  });
}

}  // namespace shearbox::cli
