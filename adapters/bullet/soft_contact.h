// Bullet's soft contact row, calibrated so that it integrates the DEM's linear spring-dashpot.
//
// Bullet turns a point's stiffness k and damping c into erp = h k / (h k + c) and
// cfm = 1 / (h k + c) (btSequentialImpulseConstraintSolver::setupContactConstraint). Solved to
// convergence, one step of the row is, with d the overlap at the start of the step and v the
// approach speed (dd/dt),
//   m* (v' - v) = -h F,   F = max(0, k d + (h k + c) v')                              (1)
// backward Euler on the spring-dashpot: it dissipates even at c = 0. With
//   c = eta sqrt(m* k) - h k                                                          (2)
// (1) becomes m* (v' - v) = -h (k d + eta sqrt(m* k) v'), the DEM's linear law (restitution set
// by eta, restitution_damping.h) integrated by symplectic Euler with an implicit dashpot. (1) is
// unconditionally stable for h k + c >= h k / 2, so c is never taken below -h k / 2: where
// eta < omega h / 2 (omega = sqrt(k / m*)) the row damps more than eta asks.
// Everything here is dimensionless or in any consistent units; no Bullet include.
#pragma once

namespace shearbox::bullet {

// Bullet's damping c for a point: (2), not below -h k / 2.
double soft_contact_damping(double stiffness, double effective_mass, double eta, double time_step);

// The restitution that (1) with the damping of soft_contact_damping gives, for eta and omega h:
// a sphere meeting a plane, iterated step by step. It depends on where in a step the sphere
// first touches (the spring acts on the whole overlap of the first step in contact): the mean,
// lowest and highest over 16 phases. omega_step -> 0 gives restitution_for_damping(linear, eta).
struct SoftRestitution {
  double mean = 0.0;
  double lowest = 0.0;
  double highest = 0.0;
};
SoftRestitution soft_contact_restitution(double eta, double omega_step);

// Whether every phase of soft_contact_restitution(eta, omega_step) is within relative_tolerance of `restitution`.
bool gives_restitution(double eta, double omega_step, double restitution, double relative_tolerance);

// The largest omega h (to 0.001) up to which gives_restitution holds; 0 if it never does.
double largest_omega_step(double eta, double restitution, double relative_tolerance);

}  // namespace shearbox::bullet
