// The units Bullet runs in, and the conversions at the adapter boundary.
//
// Bullet's tolerances are absolute numbers tuned for metre-sized bodies (collision margin 0.04,
// split-impulse threshold -0.04, restitution velocity threshold 0.2, sleeping thresholds 0.8 and
// 1.0, contact breaking threshold 0.02). A 5 mm grain in SI is 1/200 of that scale, and an
// alpha = 100 scene is 10^4 times bigger again. So Bullet sees a dimensionless world:
//   length  D           the median sphere diameter of the world's bodies
//   time    sqrt(D/g)   g = |gravity| (1 s when there is no gravity)
//   mass    rho D^3     rho the density of the first body's material
// and every input (positions, velocities, masses, inertias, gravity, stiffness) and output
// (poses, velocities, impulses) is converted here. Two scenes related by the similarity rules
// (lengths x alpha, times x sqrt(alpha), masses x alpha^3, g unchanged) are then the same
// numbers inside Bullet. No Bullet include: plain doubles.
#pragma once

#include <cmath>

namespace shearbox::bullet {

struct BulletUnits {
  double length = 1.0;  // m
  double time = 1.0;    // s
  double mass = 1.0;    // kg

  static BulletUnits make(double diameter, double gravity, double density) {
    BulletUnits u;
    u.length = diameter;
    u.time = gravity > 0.0 ? std::sqrt(diameter / gravity) : 1.0;
    u.mass = density * diameter * diameter * diameter;
    return u;
  }

  double velocity() const { return length / time; }                  // m/s
  double acceleration() const { return length / (time * time); }      // m/s^2
  double angular_velocity() const { return 1.0 / time; }              // rad/s
  double force() const { return mass * acceleration(); }              // N
  double impulse() const { return mass * velocity(); }                // N s
  double inertia() const { return mass * length * length; }           // kg m^2
  double stiffness() const { return mass / (time * time); }           // N/m
  double damping() const { return mass / time; }                      // N s/m
  double stress() const { return mass / (length * time * time); }     // Pa
};

}  // namespace shearbox::bullet
