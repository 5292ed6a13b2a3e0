// The critical time step of the DEM engine (README "Time step").
//
// Velocity Verlet is stable for a damped oscillator of natural frequency w0 and damping ratio
// zeta while dt < (2 / w0) (sqrt(1 + zeta^2) - zeta). Both laws damp with zeta = eta / 2
// (restitution_damping.h). For each pair of materials that can touch, take the stiffest contact:
// the smallest sphere at the reference overlap d = reference_overlap * r (Hertz tangent
// stiffness S_n = 2 E* sqrt(R* d), R* = r/2 with a sphere, r with a wall), and the lightest
// effective mass:
//   normal mode      k = S_n,            m = 1 / (1/M + a^2 / I_min),        a = largest sphere offset
//   tangential mode  k = S_n 4 G* / E*,  m = 1 / (1/M + (a + r)^2 / I_min)   (contact on the surface)
// halved for a sphere-sphere contact (two such bodies). The limit is the smallest of these.
#pragma once

#include "dem/dem_model.h"
#include "protocol/engine.h"

namespace shearbox::dem {

struct CriticalTimeStep {
  double limit = 0.0;     // s, the stability limit above
  double rayleigh = 0.0;  // s, pi r sqrt(rho / G) / (0.1631 nu + 0.8766) of the smallest sphere, for reference
};

CriticalTimeStep critical_time_step(const DemModel& model, const std::vector<protocol::MaterialDefinition>& materials);

}  // namespace shearbox::dem
