#include "core/time_step.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace shearbox::core {
namespace {

// The lightest bodies and smallest spheres of one material.
struct MaterialExtremes {
  bool present = false;
  double smallest_radius = std::numeric_limits<double>::infinity();
  double normal_mass = std::numeric_limits<double>::infinity();      // kg
  double tangential_mass = std::numeric_limits<double>::infinity();  // kg
  // Largest M / m over the bodies (>= 1): the contact damps with eta sqrt(M k) (M the body's
  // mass, m* of two), so a mode of effective mass m has the damping ratio eta/2 sqrt(M / m).
  double normal_mass_ratio = 1.0;
  double tangential_mass_ratio = 1.0;
};

// [p]x^T I^-1 [p]x, I diagonal (the body frame): (p x t) . I^-1 (p x t) = t . C t.
Eigen::Matrix3d compliance_matrix(const Eigen::Vector3d& p, const Eigen::Vector3d& inverse_inertia) {
  Eigen::Matrix3d cross;
  cross << 0.0, -p.z(), p.y(), p.z(), 0.0, -p.x(), -p.y(), p.x(), 0.0;
  return cross.transpose() * inverse_inertia.asDiagonal() * cross;
}

// Directions on the unit sphere (Fibonacci lattice) where tangential contacts are sampled.
std::vector<Eigen::Vector3d> sample_directions(int count) {
  std::vector<Eigen::Vector3d> directions;
  const double golden_angle = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / count;
    const double ring = std::sqrt(1.0 - z * z);
    directions.emplace_back(ring * std::cos(golden_angle * i), ring * std::sin(golden_angle * i), z);
  }
  return directions;
}

double verlet_limit(double stiffness, double mass, double damping_ratio) {
  return 2.0 * std::sqrt(mass / stiffness) * (std::sqrt(1.0 + damping_ratio * damping_ratio) - damping_ratio);
}

}  // namespace

double rotational_compliance(const Eigen::Vector3d& p, const Eigen::Vector3d& inverse_inertia) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(compliance_matrix(p, inverse_inertia), Eigen::EigenvaluesOnly);
  return solver.eigenvalues().maxCoeff();
}

// C = [p]x^T I^-1 [p]x = sum_k d_k r_k r_k^T (d = I^-1, r_k the rows of [p]x) has rank 2 (p is
// its null vector), so its largest eigenvalue is (tr + sqrt(tr^2 - 4 s)) / 2 with
//   tr = d_x (y^2 + z^2) + d_y (x^2 + z^2) + d_z (x^2 + y^2),
//   s  = sum of its principal 2 x 2 minors = |p|^2 (d_x d_y z^2 + d_x d_z y^2 + d_y d_z x^2)
// (Cauchy-Binet: r_x x r_y = z p, r_x x r_z = -y p, r_y x r_z = x p). Every term is positive but
// tr^2 - 4 s = (l1 - l2)^2, whose rounding (~1e-15 tr^2) moves the root by at most ~1e-7 tr:
// hence the margin of 1e-6 tr, so that the bound holds for the eigenvalue the solver computes too.
double rotational_compliance_bound(const Eigen::Vector3d& p, const Eigen::Vector3d& inverse_inertia) {
  const Eigen::Vector3d squared = p.cwiseProduct(p);
  const Eigen::Vector3d& d = inverse_inertia;
  const double trace =
      d.x() * (squared.y() + squared.z()) + d.y() * (squared.x() + squared.z()) + d.z() * (squared.x() + squared.y());
  const double minors = (squared.x() + squared.y() + squared.z()) *
                        (d.x() * d.y() * squared.z() + d.x() * d.z() * squared.y() + d.y() * d.z() * squared.x());
  return 0.5 * (trace + std::sqrt(std::max(0.0, trace * trace - 4.0 * minors))) + 1e-6 * trace;
}

CriticalTimeStep critical_time_step(const protocol::WorldDefinition& world, const ContactTable& contacts,
                                    double reference_overlap) {
  const std::vector<protocol::MaterialDefinition>& materials = world.materials;
  const bool friction = contacts.any_friction();
  std::vector<MaterialExtremes> extremes(materials.size());
  const std::vector<Eigen::Vector3d> directions = sample_directions(128);
  for (const protocol::BodyDefinition& body : world.bodies) {
    const Eigen::Vector3d inverse_inertia = body.principal_moments.cwiseInverse();
    const bool clump = body.sphere_count() > 1;
    double normal_compliance = 0.0;      // largest over the body's contact points, 1/kg
    double tangential_compliance = 0.0;  // 1/kg
    double smallest_radius = std::numeric_limits<double>::infinity();
    for (std::size_t s = 0; s < body.sphere_count(); ++s) {
      const Eigen::Vector3d centre = body.sphere_offset(s);  // the shape times the scale: a value
      const double radius = body.sphere_radius(s);
      smallest_radius = std::min(smallest_radius, radius);
      // A normal force passes through the sphere centre: its arm is the centre's offset.
      normal_compliance = std::max(normal_compliance, rotational_compliance(centre, inverse_inertia));
      if (!clump) {  // a sphere: exactly r^2 / I
        tangential_compliance = std::max(tangential_compliance, radius * radius * inverse_inertia.maxCoeff());
        continue;
      }
      for (const Eigen::Vector3d& n : directions) {
        const Eigen::Vector3d point = centre + radius * n;
        // The eigen solve only where it may raise the maximum: a point whose bound is below it
        // cannot, so the maximum is the one solving at every point gives, bit for bit.
        if (rotational_compliance_bound(point, inverse_inertia) < tangential_compliance) continue;
        tangential_compliance = std::max(tangential_compliance, rotational_compliance(point, inverse_inertia));
      }
    }
    auto& e = extremes[static_cast<std::size_t>(body.material)];
    e.present = true;
    e.smallest_radius = std::min(e.smallest_radius, smallest_radius);
    const double inverse_mass = 1.0 / body.mass;
    e.normal_mass = std::min(e.normal_mass, 1.0 / (inverse_mass + normal_compliance));
    e.tangential_mass = std::min(e.tangential_mass, 1.0 / (inverse_mass + tangential_compliance));
    e.normal_mass_ratio = std::max(e.normal_mass_ratio, 1.0 + body.mass * normal_compliance);
    e.tangential_mass_ratio = std::max(e.tangential_mass_ratio, 1.0 + body.mass * tangential_compliance);
  }

  CriticalTimeStep result{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  auto consider = [&](const MaterialExtremes& e, int material_a, int material_b, bool with_wall) {
    const ContactParameters& p = contacts(material_a, material_b);
    if (!p.defined) return;
    const double radius = e.smallest_radius;
    const double effective_radius = with_wall ? radius : 0.5 * radius;
    const double mass_factor = with_wall ? 1.0 : 0.5;
    const double normal_stiffness = linear_normal_stiffness(p.effective_modulus, effective_radius, reference_overlap, radius);
    const double damping_ratio = 0.5 * p.damping * std::sqrt(e.normal_mass_ratio);
    result.limit = std::min(result.limit, verlet_limit(normal_stiffness, mass_factor * e.normal_mass, damping_ratio));
    if (friction && p.friction > 0.0) {
      const double tangential_stiffness = normal_stiffness * 4.0 * p.effective_shear_modulus / p.effective_modulus;
      const double tangential_damping_ratio = 0.5 * p.damping * std::sqrt(e.tangential_mass_ratio);
      result.limit = std::min(result.limit, verlet_limit(tangential_stiffness, mass_factor * e.tangential_mass,
                                                         tangential_damping_ratio));
    }
  };
  for (std::size_t a = 0; a < extremes.size(); ++a) {
    if (!extremes[a].present) continue;
    const auto& m = materials[a];
    if (!m.rigid) {
      const double shear_modulus = m.youngs_modulus / (2.0 * (1.0 + m.poisson_ratio));
      result.rayleigh = std::min(result.rayleigh, std::numbers::pi * extremes[a].smallest_radius *
                                                      std::sqrt(m.density / shear_modulus) /
                                                      (0.1631 * m.poisson_ratio + 0.8766));
    }
    for (std::size_t b = 0; b < extremes.size(); ++b) {
      if (!extremes[b].present) continue;
      // The smaller of the two materials' extremes bounds every contact between them.
      MaterialExtremes pair = extremes[a];
      pair.smallest_radius = std::min(pair.smallest_radius, extremes[b].smallest_radius);
      pair.normal_mass = std::min(pair.normal_mass, extremes[b].normal_mass);
      pair.tangential_mass = std::min(pair.tangential_mass, extremes[b].tangential_mass);
      pair.normal_mass_ratio = std::max(pair.normal_mass_ratio, extremes[b].normal_mass_ratio);
      pair.tangential_mass_ratio = std::max(pair.tangential_mass_ratio, extremes[b].tangential_mass_ratio);
      consider(pair, static_cast<int>(a), static_cast<int>(b), false);
    }
    for (const protocol::WallDefinition& wall : world.walls)
      consider(extremes[a], static_cast<int>(a), wall.material, true);
  }
  return result;
}

double chosen_time_step(const scene::DemNumerics& numerics, double limit) {
  if (!numerics.time_step) return numerics.time_step_fraction.value_or(scene::kDefaultTimeStepFraction) * limit;
  if (*numerics.time_step > limit && !numerics.force_time_step) {
    std::ostringstream message;
    message.precision(4);
    message << "/numerics/dem/time_step: " << *numerics.time_step << " s is above the stability limit " << limit
            << " s (README \"Time step\"); lower it, use time_step_fraction, "
            << "or set /numerics/dem/force_time_step to true";
    throw std::invalid_argument(message.str());
  }
  return *numerics.time_step;
}

}  // namespace shearbox::core
