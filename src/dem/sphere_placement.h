// Where a body's spheres are: x_s = x_b + R(q_b) o_s (o_s the sphere's offset in the body frame,
// at the size scale now; a single sphere sits at its body's centre).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "dem/dem_model.h"

namespace shearbox::dem {

// Sphere s of body b: x_b + R(q_b) o_s for a clump's sphere, x_b for a single sphere. The drift
// places its bodies' spheres with it (DemEngine::kick_drift), and place_spheres below.
template <bool kClumps>
[[gnu::always_inline]] inline Eigen::Vector3d placed_sphere(const DemModel& model, const DemData& data, std::int64_t b,
                                                            std::int64_t s) {
  if constexpr (kClumps) {
    // Formed first, as a stored offset was, so that R times it sums in the same order.
    const Eigen::Vector3d offset = sphere_offset_now(model, data, s);
    return data.position[b] + data.rotation[b] * offset;
  } else {
    return data.position[b];
  }
}

// Every sphere's position from its body's position and R(q) in `data` into `positions`, which the
// caller sizes to the spheres: an `omp for` shared by a team, or one thread's loop outside a
// parallel region. The same positions as the step's.
void place_spheres(const DemModel& model, const DemData& data, std::vector<Eigen::Vector3d>& positions);

}  // namespace shearbox::dem
