// From the scene's clump templates to concrete clumps in their principal frame, and the
// deterministic random numbers that draw their sizes.
#include "clump/clump_template.h"

#include <stdexcept>
#include <string>

namespace shearbox::clump {

scene::ClumpTemplate pair_template(double overlap) {
  if (!(overlap >= 0.0 && overlap < 1.0))
    throw std::invalid_argument("pair overlap must be in [0, 1) (got " + std::to_string(overlap) + ")");
  const double half_separation = 0.5 * (1.0 - overlap);
  scene::ClumpTemplate pair;
  pair.name = "pair";
  pair.pair_overlap = overlap;
  pair.spheres = {scene::TemplateSphere{{-half_separation, 0.0, 0.0}, 1.0},
                  scene::TemplateSphere{{half_separation, 0.0, 0.0}, 1.0}};
  return pair;
}

ClumpGeometry template_geometry(const scene::ClumpTemplate& clump_template, double diameter) {
  ClumpGeometry geometry;
  geometry.centres.reserve(clump_template.spheres.size());
  geometry.radii.reserve(clump_template.spheres.size());
  for (const scene::TemplateSphere& sphere : clump_template.spheres) {
    geometry.centres.emplace_back(sphere.centre[0] * diameter, sphere.centre[1] * diameter,
                                  sphere.centre[2] * diameter);
    geometry.radii.push_back(0.5 * sphere.diameter * diameter);
  }
  return geometry;
}

ClumpShape make_clump_shape(const scene::ClumpTemplate& clump_template, double diameter, double density,
                            scene::MassPropertiesMethod method, double voxel_size) {
  const ClumpGeometry geometry = template_geometry(clump_template, diameter);
  ClumpShape shape;
  shape.diameter = diameter;
  shape.mass_properties = method == scene::MassPropertiesMethod::voxel
                              ? voxel_mass_properties(geometry, density, voxel_size)
                              : exact_mass_properties(geometry, density);
  const Eigen::Matrix3d& template_from_body_matrix = shape.mass_properties.principal_axes;
  shape.body_offsets.reserve(geometry.centres.size());
  for (const Eigen::Vector3d& centre : geometry.centres)
    shape.body_offsets.push_back(template_from_body_matrix.transpose() *
                                 (centre - shape.mass_properties.centre_of_mass));
  shape.radii = geometry.radii;
  shape.template_from_body = Eigen::Quaterniond(template_from_body_matrix).normalized();
  return shape;
}

std::uint64_t Random::next_u64() {
  // splitmix64 (Steele, Lea and Flood 2014; constants of Vigna's reference implementation).
  state_ += 0x9E3779B97F4A7C15ULL;
  std::uint64_t z = state_;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

double Random::uniform01() {
  // The top 53 bits as a multiple of 2^-53: exact, and always below 1.
  return static_cast<double>(next_u64() >> 11) * 0x1.0p-53;
}

double draw_diameter(const scene::SizeDistribution& distribution, Random& random) {
  switch (distribution.distribution) {
    case scene::SizeDistributionKind::uniform:
      return distribution.mean * random.uniform(distribution.min_factor, distribution.max_factor);
    case scene::SizeDistributionKind::constant:
      return distribution.mean;
  }
  throw std::invalid_argument("size distribution: unknown kind");
}

}  // namespace shearbox::clump
