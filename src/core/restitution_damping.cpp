#include "core/restitution_damping.h"

#include <cmath>
#include <stdexcept>

namespace shearbox::core {
namespace {

// Dimensionless impact: m* = 1, elastic force x^p (p = 3/2 Hertz, 1 linear), approach speed 1.
//   x'' = -max(0, x^p + eta sqrt(p x^(p-1)) x'),  x(0) = 0, x'(0) = 1
// integrated with classical RK4 until the spheres separate (x back to 0). Once the force is
// clipped the motion is free, so the exit speed is the speed when the clipping starts for good.
struct ImpactState {
  double overlap;
  double rate;
};

double clipped_force(bool hertz, double eta, const ImpactState& s) {
  const double x = std::max(s.overlap, 0.0);
  const double root = std::sqrt(x);
  const double elastic = hertz ? x * root : x;       // x^(3/2) or x
  const double stiffness = hertz ? 1.5 * root : 1.0;  // S = dF/dx
  const double force = elastic + eta * std::sqrt(stiffness) * s.rate;
  return force > 0.0 ? force : 0.0;
}

}  // namespace

double restitution_for_damping(scene::ContactLaw law, double eta) {
  const bool hertz = law == scene::ContactLaw::hertz_mindlin;
  // The undamped contact lasts about 3.2 (Hertz, in this scaling) or pi (linear). At this step
  // e changes by 3e-7 against a step ten times smaller (measured for eta = 0.1 and 0.5); near
  // x = 0 the Hertz stiffness is singular, which costs RK4 its order there, not convergence.
  const double step = 2.0e-4;
  ImpactState s{0.0, 1.0};
  for (int i = 0; i < 10'000'000; ++i) {
    auto derivative = [&](const ImpactState& y) {
      return ImpactState{y.rate, -clipped_force(hertz, eta, y)};
    };
    const ImpactState k1 = derivative(s);
    const ImpactState k2 = derivative({s.overlap + 0.5 * step * k1.overlap, s.rate + 0.5 * step * k1.rate});
    const ImpactState k3 = derivative({s.overlap + 0.5 * step * k2.overlap, s.rate + 0.5 * step * k2.rate});
    const ImpactState k4 = derivative({s.overlap + step * k3.overlap, s.rate + step * k3.rate});
    const ImpactState next{s.overlap + step / 6.0 * (k1.overlap + 2.0 * k2.overlap + 2.0 * k3.overlap + k4.overlap),
                           s.rate + step / 6.0 * (k1.rate + 2.0 * k2.rate + 2.0 * k3.rate + k4.rate)};
    if (next.overlap <= 0.0 && next.rate < 0.0) return -next.rate;
    // Clipped for good: the force is zero and stays zero while separating.
    if (next.rate < 0.0 && clipped_force(hertz, eta, next) == 0.0) return -next.rate;
    s = next;
  }
  throw std::runtime_error("restitution_for_damping: the impact did not end");
}

double damping_for_restitution(scene::ContactLaw law, double restitution) {
  if (!(restitution > 0.0 && restitution <= 1.0))
    throw std::invalid_argument("restitution must be in (0, 1]");
  if (restitution == 1.0) return 0.0;
  double low = 0.0;   // e(low) > restitution
  double high = 1.0;  // grown until e(high) < restitution
  while (restitution_for_damping(law, high) > restitution) high *= 2.0;
  for (int i = 0; i < 60 && high - low > 1e-10 * high; ++i) {
    const double middle = 0.5 * (low + high);
    (restitution_for_damping(law, middle) > restitution ? low : high) = middle;
  }
  return 0.5 * (low + high);
}

}  // namespace shearbox::core
