#include "dem/time_step.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace shearbox::dem {
namespace {

// The lightest bodies and smallest spheres of one material.
struct MaterialExtremes {
  bool present = false;
  double smallest_radius = std::numeric_limits<double>::infinity();
  double normal_mass = std::numeric_limits<double>::infinity();      // kg
  double tangential_mass = std::numeric_limits<double>::infinity();  // kg
};

double verlet_limit(double stiffness, double mass, double damping_ratio) {
  return 2.0 * std::sqrt(mass / stiffness) * (std::sqrt(1.0 + damping_ratio * damping_ratio) - damping_ratio);
}

}  // namespace

CriticalTimeStep critical_time_step(const DemModel& model, const std::vector<protocol::MaterialDefinition>& materials) {
  std::vector<MaterialExtremes> extremes(materials.size());
  for (std::int64_t b = 0; b < model.body_count(); ++b) {
    const std::int32_t first = model.body_first_sphere[b];
    const double inertia = model.body_inertia[b].minCoeff();
    double largest_offset = 0.0;
    double smallest_radius = std::numeric_limits<double>::infinity();
    double largest_reach = 0.0;
    for (std::int32_t s = first; s < first + model.body_sphere_count[b]; ++s) {
      largest_offset = std::max(largest_offset, model.sphere_offset[s].norm());
      largest_reach = std::max(largest_reach, model.sphere_offset[s].norm() + model.sphere_radius[s]);
      smallest_radius = std::min(smallest_radius, model.sphere_radius[s]);
    }
    auto& e = extremes[model.sphere_material[first]];
    e.present = true;
    e.smallest_radius = std::min(e.smallest_radius, smallest_radius);
    const double inverse_mass = model.body_inverse_mass[b];
    e.normal_mass = std::min(e.normal_mass, 1.0 / (inverse_mass + largest_offset * largest_offset / inertia));
    e.tangential_mass = std::min(e.tangential_mass, 1.0 / (inverse_mass + largest_reach * largest_reach / inertia));
  }

  CriticalTimeStep result{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  auto consider = [&](const MaterialExtremes& e, int material_a, int material_b, bool with_wall) {
    const ContactParameters& p = model.contacts(material_a, material_b);
    if (!p.defined) return;
    const double radius = e.smallest_radius;
    const double effective_radius = with_wall ? radius : 0.5 * radius;
    const double mass_factor = with_wall ? 1.0 : 0.5;
    const double normal_stiffness =
        2.0 * p.effective_modulus * std::sqrt(effective_radius * model.reference_overlap * radius);
    const double damping_ratio = 0.5 * p.damping;
    result.limit = std::min(result.limit, verlet_limit(normal_stiffness, mass_factor * e.normal_mass, damping_ratio));
    if (model.features.friction && p.friction > 0.0) {
      const double tangential_stiffness = normal_stiffness * 4.0 * p.effective_shear_modulus / p.effective_modulus;
      result.limit =
          std::min(result.limit, verlet_limit(tangential_stiffness, mass_factor * e.tangential_mass, damping_ratio));
    }
  };
  for (std::size_t a = 0; a < extremes.size(); ++a) {
    if (!extremes[a].present) continue;
    const auto& m = materials[a];
    if (!m.rigid) {
      const double shear_modulus = m.youngs_modulus / (2.0 * (1.0 + m.poisson_ratio));
      result.rayleigh = std::min(result.rayleigh, std::numbers::pi * extremes[a].smallest_radius *
                                                      std::sqrt(m.density / shear_modulus) /
                                                      (0.1631 * m.poisson_ratio + 0.8766));
    }
    for (std::size_t b = 0; b < extremes.size(); ++b) {
      if (!extremes[b].present) continue;
      // The smaller of the two materials' extremes bounds every contact between them.
      MaterialExtremes pair = extremes[a];
      pair.smallest_radius = std::min(pair.smallest_radius, extremes[b].smallest_radius);
      pair.normal_mass = std::min(pair.normal_mass, extremes[b].normal_mass);
      pair.tangential_mass = std::min(pair.tangential_mass, extremes[b].tangential_mass);
      consider(pair, static_cast<int>(a), static_cast<int>(b), false);
    }
    for (const std::int32_t wall_material : model.wall_material)
      consider(extremes[a], static_cast<int>(a), wall_material, true);
  }
  return result;
}

}  // namespace shearbox::dem
