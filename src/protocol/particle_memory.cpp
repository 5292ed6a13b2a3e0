#include "protocol/particle_memory.h"

#include <fmt/format.h>
#include <unistd.h>

#include <numbers>

#include "scene/scene_error.h"

namespace shearbox::protocol {

ParticleMemoryEstimate estimate_particle_memory(const scene::SceneSpec& scene) {
  ParticleMemoryEstimate estimate;
  for (const auto& population : scene.particles) {
    const scene::ClumpTemplate* clump_template = scene.find_template(population.template_name);
    const double spheres_each = clump_template ? static_cast<double>(clump_template->spheres.size()) : 1.0;
    double particles = 0.0;
    if (population.count) {
      particles = static_cast<double>(*population.count);
    } else if (population.total_mass) {
      // At least this many: every particle at the largest diameter.
      const scene::Material* material = scene.find_material(population.material);
      double template_volume = 0.0;  // units of D^3
      if (clump_template)
        for (const auto& sphere : clump_template->spheres)
          template_volume += std::numbers::pi / 6.0 * sphere.diameter * sphere.diameter * sphere.diameter;
      else
        template_volume = std::numbers::pi / 6.0;
      const double largest = population.diameter.mean * population.diameter.max_factor;
      const double largest_mass = material ? material->density * template_volume * largest * largest * largest : 0.0;
      if (largest_mass > 0.0) particles = *population.total_mass / largest_mass;
    }
    estimate.particles += particles;
    estimate.spheres += particles * spheres_each;
  }
  estimate.bytes = estimate.spheres * kBytesPerSphere;
  return estimate;
}

double physical_memory_bytes() {
  return static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
}

void check_particle_memory(const scene::SceneSpec& scene, double available_bytes) {
  const ParticleMemoryEstimate estimate = estimate_particle_memory(scene);
  if (estimate.bytes <= available_bytes) return;
  throw scene::SceneError(std::vector<scene::SceneIssue>{
      {"/particles", fmt::format("{:.6g} particles ({:.6g} spheres) need an estimated {:.6g} bytes of memory "
                                 "({} bytes a sphere), more than this machine's {:.6g} bytes; give fewer particles",
                                 estimate.particles, estimate.spheres, estimate.bytes, kBytesPerSphere,
                                 available_bytes)}});
}

}  // namespace shearbox::protocol
