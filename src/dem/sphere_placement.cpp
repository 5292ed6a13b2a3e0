#include "dem/sphere_placement.h"

namespace shearbox::dem {

namespace {

template <bool kClumps>
void place(const DemModel& model, const DemData& data, std::vector<Eigen::Vector3d>& positions) {
  const std::int64_t sphere_count = model.sphere_count();
#pragma omp for schedule(static)
  for (std::int64_t s = 0; s < sphere_count; ++s) positions[s] = placed_sphere<kClumps>(model, data, model.sphere_body[s], s);
}

}  // namespace

void place_spheres(const DemModel& model, const DemData& data, std::vector<Eigen::Vector3d>& positions) {
  if (model.features.clumps)
    place<true>(model, data, positions);
  else
    place<false>(model, data, positions);
}

}  // namespace shearbox::dem
