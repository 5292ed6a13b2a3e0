// The fabric of the contacts between clumps at one instant: the second-order fabric tensor of
// their contact normals, its anisotropy, and the coordination per clump.
//
// The sphere contacts are merged per pair of bodies (a clump pair may touch at several spheres):
// the pair's normal n is the normalised sum of its sphere contacts' unit normals, each pointing
// from the lower-numbered body to the other; walls are left out. Over the N_c pairs:
//   fabric tensor   F_ij = (1 / N_c) sum_c n_i n_j       (trace 1; isotropic: I / 3)
//   anisotropy      a = sqrt(3/2 D:D), D = F - I / 3     (0 isotropic, 1 all normals along one line)
//   direction       the unit eigenvector of F's largest eigenvalue (sign: first nonzero of z, x, y
//                   positive), the direction most contacts point along
//   coordination    2 N_c / bodies (contacts per clump, not per sphere)
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <span>

#include "core/engine.h"

namespace shearbox::protocol {

struct FabricFigures {
  std::int64_t contacts = 0;                   // N_c, clump pairs in contact
  double coordination = 0.0;                   // 2 N_c / bodies
  std::array<double, 6> tensor{};              // F: xx, yy, zz, xy, xz, yz
  double anisotropy = 0.0;                     // a
  std::array<double, 3> principal_direction{};  // unit vector (0 without contacts)
  double principal_value = 0.0;                // the largest eigenvalue of F
};

// `contacts` between spheres of bodies 0 .. body_count - 1 (and walls, left out).
FabricFigures measure_fabric(std::span<const ContactView> contacts, std::size_t body_count);

// The engine's contacts now.
FabricFigures measure_fabric(const Engine& engine);

}  // namespace shearbox::protocol
