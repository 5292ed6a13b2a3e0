#include "protocol/particle_memory.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "protocol/shear_box.h"
#include "scene/scene_error.h"

namespace shearbox::protocol {
namespace {

// The most cells insertion's grid can have for `population`: its cells are 2 x the template's
// bounding radius (at least half a D) x the largest diameter drawn (at least min_factor x mean)
// x the insertion size, over the insertion region.
double insertion_cells(const scene::SceneSpec& scene, const scene::ParticlePopulation& population) {
  std::array<double, 3> extent{};
  double size_factor = 1.0;
  if (population.insertion_region) {
    for (int axis = 0; axis < 3; ++axis)
      extent[axis] = (*population.insertion_region)[1][axis] - (*population.insertion_region)[0][axis];
  } else if (scene.shear_box) {
    const scene::ShearBox& box = *scene.shear_box;
    extent = {box.length, box.width, fill_top(box, scene.protocol) - shear_box_levels(box).bottom};
    if (scene.protocol.packing == scene::PackingMethod::growth) size_factor = scene.protocol.growth.initial_size_factor;
  }
  const double smallest_largest = population.diameter.mean *
                                  (population.diameter.distribution == scene::SizeDistributionKind::constant
                                       ? 1.0
                                       : population.diameter.min_factor);
  const double cell = smallest_largest * size_factor;  // 2 x (reach >= D/2) x D x factor
  if (!(cell > 0.0)) return 0.0;  // invalid sizes: refused by validation
  double cells = 1.0;
  for (const double length : extent) cells *= std::max(1.0, std::ceil(length / cell));
  return cells;
}

}  // namespace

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
    estimate.insertion_cells = std::max(estimate.insertion_cells, insertion_cells(scene, population));
  }
  estimate.bytes = estimate.spheres * kBytesPerSphere + estimate.insertion_cells * kBytesPerInsertionCell;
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
                                 "({} bytes a sphere, and {:.6g} cells of the insertion grid at {} bytes a cell), more "
                                 "than this machine's {:.6g} bytes; give fewer particles (or a larger "
                                 "/protocol/growth/initial_size_factor, if the grid is the most of it)",
                                 estimate.particles, estimate.spheres, estimate.bytes, kBytesPerSphere,
                                 estimate.insertion_cells, kBytesPerInsertionCell, available_bytes)}});
}

}  // namespace shearbox::protocol
