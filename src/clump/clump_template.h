// Clump templates and size distributions: from the scene's templates to concrete clumps whose
// spheres are given in the principal (body) frame, with their mass properties.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "clump/mass_properties.h"
#include "scene/scene_spec.h"

namespace shearbox::clump {

// A clump of a given diameter, ready for an engine.
struct ClumpShape {
  double diameter = 0.0;  // m, the clump's D
  MassProperties mass_properties;  // template frame quantities, and principal axes
  // Sphere centres relative to the centre of mass in the principal (body) frame, m.
  std::vector<Eigen::Vector3d> body_offsets;
  std::vector<double> radii;  // m
  // Rotation from the body (principal) frame to the template frame: q_space_from_body =
  // q_space_from_template * template_from_body.
  Eigen::Quaterniond template_from_body = Eigen::Quaterniond::Identity();
};

// The paper's pair (NOTES.md, "Overlap"): two spheres of diameter 1 (units of D), centres
// (1 - overlap) apart on the template x axis, centred on the origin. overlap in [0, 1).
scene::ClumpTemplate pair_template(double overlap);

// Template geometry scaled by the diameter D (m).
ClumpGeometry template_geometry(const scene::ClumpTemplate& clump_template, double diameter);

// Mass properties and body-frame spheres for one clump. `voxel_size` in m (used by voxel only).
ClumpShape make_clump_shape(const scene::ClumpTemplate& clump_template, double diameter, double density,
                            scene::MassPropertiesMethod method, double voxel_size);

// Deterministic random numbers for a given seed, identical on every platform (splitmix64;
// std::uniform_real_distribution is implementation-defined, so it is not used).
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next_u64();
  double uniform01();  // in [0, 1), 53 random bits
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  std::uint64_t state() const { return state_; }
  void set_state(std::uint64_t state) { state_ = state; }

 private:
  std::uint64_t state_;
};

// Draws one diameter (m) of the distribution.
double draw_diameter(const scene::SizeDistribution& distribution, Random& random);

}  // namespace shearbox::clump
