// The critical time step of the soft-contact laws (README "Time step"), from the world definition
// alone: any engine, and the CLI, compute it without building an engine.
//
// Velocity Verlet is stable for a damped oscillator of natural frequency w0 and damping ratio
// zeta while dt < (2 / w0) (sqrt(1 + zeta^2) - zeta). Both laws damp with eta sqrt(M k)
// (restitution_damping.h, M the translational m*), so a mode of effective mass m has
// zeta = eta/2 sqrt(M / m), taken at the largest M / m of the bodies. For each pair of materials
// that can touch, take the stiffest contact:
// the smallest sphere at the reference overlap d = reference_overlap * r (Hertz tangent
// stiffness S_n = 2 E* sqrt(R* d), R* = r/2 with a sphere, r with a wall), and the lightest
// effective mass at a contact point p of a body (mass M, principal inertia I) for the worst
// force direction, 1/m = 1/M + max_t (p x t) . I^-1 (p x t):
//   normal mode      k = S_n,            p = a sphere centre (a normal force passes through it)
//   tangential mode  k = S_n 4 G* / E*,  p = a point of a sphere surface (128 sampled directions
//                                         per sphere; exact r^2/I for a lone sphere: m = 2M/7)
// halved for a sphere-sphere contact (two such bodies). The limit is the smallest of these.
#pragma once

#include "core/contact_parameters.h"
#include "core/engine.h"
#include "scene/scene_spec.h"

namespace shearbox::core {

// Largest (p x t) . I^-1 (p x t) over unit t (1/kg): the largest eigenvalue of
// [p]x^T I^-1 [p]x, I diagonal (the body frame); 1/M plus this is the inverse effective mass at
// the contact point p for the worst force direction.
double rotational_compliance(const Eigen::Vector3d& p, const Eigen::Vector3d& inverse_inertia);
// An upper bound of it without the eigen solve, within a millionth of it: critical_time_step
// solves only at the sampled points whose bound exceeds the maximum so far (the same maximum,
// bit for bit; 70,000 solves of 2.56e6 points on the bench's 2e4-sphere lattice).
double rotational_compliance_bound(const Eigen::Vector3d& p, const Eigen::Vector3d& inverse_inertia);

struct CriticalTimeStep {
  double limit = 0.0;     // s, the stability limit above
  double rayleigh = 0.0;  // s, pi r sqrt(rho / G) / (0.1631 nu + 0.8766) of the smallest sphere, for reference
};

// The bodies at their defined (full) size; `contacts` built from the same world's materials and
// interactions; reference_overlap of the smaller radius (the stiffness is taken there).
CriticalTimeStep critical_time_step(const protocol::WorldDefinition& world, const ContactTable& contacts,
                                    double reference_overlap);

// The step a soft-contact engine runs at, s: `numerics.time_step` if given (std::invalid_argument
// naming /numerics/dem/time_step when it is above `limit` and force_time_step is false), else
// time_step_fraction (default kDefaultTimeStepFraction) x `limit`. The DEM engine and the LIGGGHTS
// deck both take their step from here, so they run at the same one.
double chosen_time_step(const scene::DemNumerics& numerics, double limit);

}  // namespace shearbox::core
