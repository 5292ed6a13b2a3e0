// From a requested coefficient of restitution to the damping coefficient that produces it.
//
// Both contact laws damp with F_d = -eta sqrt(m* S) v_n, S the tangent stiffness dF_el/d(delta)
// (Hertz: S = 2 E* sqrt(R* delta); linear: S = k). With the total force clipped at zero (no
// attraction), the contact ends before the overlap returns to zero, so the usual closed forms
// (e.g. eta = -2 sqrt(5/6) ln e / sqrt(ln^2 e + pi^2) for Hertz) give a higher restitution than
// requested. Both laws are self-similar in the impact speed, so e depends on eta alone: we
// integrate the dimensionless impact accurately and invert e(eta) by bisection.
#pragma once

#include "scene/scene_spec.h"

namespace shearbox::core {

// Restitution of one impact for a damping coefficient eta >= 0, force clipped at zero.
double restitution_for_damping(scene::ContactLaw law, double eta);

// The eta >= 0 with restitution_for_damping(law, eta) == restitution (to 1e-10 relative in eta), restitution in (0, 1].
double damping_for_restitution(scene::ContactLaw law, double restitution);

}  // namespace shearbox::core
