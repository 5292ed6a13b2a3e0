// Force chains at one instant: how unevenly the particles share the load, and how far the
// contacts carrying more than the mean force line up into chains.
//
// The particles' contacts are merged per pair of bodies (a clump pair may touch at several
// spheres): f = the sum of their normal forces; only pairs in compression (f > 0) count, and
// walls are left out (a chain ends at a wall). With <f> the mean over those pairs:
//   strong contacts   f > <f> (the "strong network" of Radjai et al. 1998)
//   tail decay rate   beta of P(x) ~ exp(-beta x) for x = f / <f> > 1; beta = 1 / mean(x - 1)
//                     over the strong contacts, the maximum-likelihood rate of that tail
//                     (packings of spheres give about 1 to 1.5)
//   chains            quasi-linear paths of strong contacts: from the strongest unassigned
//                     contact, a chain is extended at each end by the strong contact of the
//                     end body whose direction turns least from the last link, if it turns by
//                     less than max_link_angle; each contact belongs to one chain at most.
//                     Chains of 3 bodies or more are counted; a chain's span is the distance
//                     between its two end bodies' centres of mass.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <numbers>
#include <span>

#include "core/engine.h"

namespace shearbox::protocol {

struct ForceChainFigures {
  std::int64_t contacts = 0;          // particle pairs in compression
  double mean_force = 0.0;            // N, <f>
  double strong_fraction = 0.0;       // share of the pairs with f > <f>
  double strong_force_share = 0.0;    // share of the sum of f those pairs carry
  double largest_force_ratio = 0.0;   // max f / <f>
  double tail_decay_rate = 0.0;       // beta (0 without strong contacts)
  std::int64_t chains = 0;            // chains of >= 3 bodies
  double mean_chain_bodies = 0.0;     // over those chains
  std::int64_t longest_chain_bodies = 0;
  double mean_chain_span = 0.0;       // in units of `length_unit` (the mean particle diameter)
  double longest_chain_span = 0.0;    // idem, the largest span
};

inline constexpr double kDefaultMaxLinkAngle = std::numbers::pi / 4.0;  // rad, 45 degrees

// `contacts` index `body_position` through body_a and body_b. Deterministic: ties are broken by
// body indices.
ForceChainFigures measure_force_chains(std::span<const ContactView> contacts,
                                       std::span<const Eigen::Vector3d> body_position, double length_unit,
                                       double max_link_angle = kDefaultMaxLinkAngle);

// The engine's contacts and bodies now.
ForceChainFigures measure_force_chains(const Engine& engine, double length_unit);

}  // namespace shearbox::protocol
