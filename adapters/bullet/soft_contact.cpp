#include "bullet/soft_contact.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace shearbox::bullet {

double soft_contact_damping(double stiffness, double effective_mass, double eta, double time_step) {
  const double calibrated = eta * std::sqrt(effective_mass * stiffness) - time_step * stiffness;
  return std::max(calibrated, -0.5 * time_step * stiffness);
}

SoftRestitution soft_contact_restitution(double eta, double omega_step) {
  // Units: m* = 1, k = 1 (omega = 1), impact speed 1; the step is h = omega_step.
  const double h = omega_step;
  const double c = soft_contact_damping(1.0, 1.0, eta, h);
  constexpr int kPhases = 16;
  SoftRestitution result{0.0, std::numeric_limits<double>::infinity(), 0.0};
  for (int p = 0; p < kPhases; ++p) {
    // The first step that starts in contact: the sphere crossed the plane a fraction of a step earlier.
    double overlap = h * (static_cast<double>(p) + 0.5) / kPhases;
    double speed = 1.0;  // approach speed, > 0 towards the plane
    // A contact lasts about pi / omega; 100 times that bounds any damped one.
    for (int n = 0; n < static_cast<int>(100.0 * 3.2 / h) + 10 && overlap > 0.0; ++n) {
      const double next = (speed - h * overlap) / (1.0 + h * (h + c));  // (1) solved for v'
      if (overlap + (h + c) * next > 0.0) speed = next;                // else F = 0: v' = v
      overlap += h * speed;
    }
    const double restitution = -speed;  // rebound speed / impact speed
    result.mean += restitution / kPhases;
    result.lowest = std::min(result.lowest, restitution);
    result.highest = std::max(result.highest, restitution);
  }
  return result;
}

bool gives_restitution(double eta, double omega_step, double restitution, double relative_tolerance) {
  const SoftRestitution given = soft_contact_restitution(eta, omega_step);
  return std::abs(given.lowest - restitution) <= relative_tolerance * restitution &&
         std::abs(given.highest - restitution) <= relative_tolerance * restitution;
}

double largest_omega_step(double eta, double restitution, double relative_tolerance) {
  constexpr double kResolution = 0.001;
  double largest = 0.0;
  for (double omega_step = kResolution; omega_step <= 4.0; omega_step += kResolution) {
    if (!gives_restitution(eta, omega_step, restitution, relative_tolerance)) break;
    largest = omega_step;
  }
  return largest;
}

}  // namespace shearbox::bullet
