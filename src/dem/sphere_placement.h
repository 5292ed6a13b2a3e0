// Where a body's spheres are: x_s = x_b + R(q_b) o_s (o_s the sphere's offset in the body frame,
// at the size scale now; a single sphere sits at its body's centre).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "dem/dem_model.h"

namespace shearbox::dem {

// Every sphere's position from its body's position and R(q) in `data` into `positions`, which the
// caller sizes to the spheres: an `omp for` shared by a team, or one thread's loop outside a
// parallel region.
// The drift places its bodies' spheres with the same expressions, so the positions are those
// of the step (DemEngine::kick_drift).
void place_spheres(const DemModel& model, const DemData& data, std::vector<Eigen::Vector3d>& positions);

}  // namespace shearbox::dem
