#include "dem/sphere_placement.h"

namespace shearbox::dem {

void place_spheres(const DemModel& model, const DemData& data, std::vector<Eigen::Vector3d>& positions) {
  const std::int64_t sphere_count = model.sphere_count();
  if (!model.features.clumps) {
#pragma omp for schedule(static)
    for (std::int64_t s = 0; s < sphere_count; ++s) positions[s] = data.position[model.sphere_body[s]];
    return;
  }
#pragma omp for schedule(static)
  for (std::int64_t s = 0; s < sphere_count; ++s) {
    const std::int32_t b = model.sphere_body[s];
    positions[s] = data.position[b] + data.rotation[b] * data.sphere_offset[s];
  }
}

}  // namespace shearbox::dem
