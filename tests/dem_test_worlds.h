// Small worlds for the DEM engine's physics tests (tests/dem_*_test.cpp), written once here:
// materials, interactions, a sphere, a clump from clump::make_clump_shape, plane walls, the
// numerics with an explicit step, a hash of the state, and the closed forms of Hertz's impact.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "clump/clump_template.h"
#include "dem/dem_engine.h"
#include "dem/rigid_body_integrator.h"
#include "core/engine.h"
#include "scene/scene_spec.h"

namespace shearbox::dem::testing {

// ---- materials and interactions ----

// A deformable material. Defaults: a stiff-ish rubber-like glass of 2500 kg/m^3, soft enough
// that the critical step stays large.
inline protocol::MaterialDefinition elastic_material(double youngs_modulus = 1.0e8, double poisson_ratio = 0.3,
                                                     double density = 2500.0, std::string name = "grain") {
  protocol::MaterialDefinition m;
  m.name = std::move(name);
  m.density = density;
  m.youngs_modulus = youngs_modulus;
  m.poisson_ratio = poisson_ratio;
  return m;
}

// A rigid wall material: adds nothing to the compliances, so only the particle's constants count.
inline protocol::MaterialDefinition rigid_material(std::string name = "wall") {
  protocol::MaterialDefinition m;
  m.name = std::move(name);
  m.rigid = true;
  return m;
}

inline protocol::InteractionDefinition interaction(int material_a, int material_b, double friction,
                                                   double restitution) {
  return {material_a, material_b, friction, restitution};
}

// E* of two equal elastic spheres (a = b) or of a sphere on a rigid wall (b = rigid), Pa.
inline double effective_modulus(const protocol::MaterialDefinition& a, const protocol::MaterialDefinition& b) {
  auto compliance = [](const protocol::MaterialDefinition& m) {
    return m.rigid ? 0.0 : (1.0 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus;
  };
  return 1.0 / (compliance(a) + compliance(b));
}

// ---- bodies ----

inline double sphere_mass(double radius, double density) {
  return 4.0 / 3.0 * std::numbers::pi * radius * radius * radius * density;
}

// A solid sphere: I = 2/5 m r^2 about every axis.
inline protocol::BodyDefinition sphere(double radius, double density, int material, const Eigen::Vector3d& position,
                                       const Eigen::Vector3d& velocity = Eigen::Vector3d::Zero()) {
  protocol::BodyDefinition body;
  body.set_spheres({Eigen::Vector3d::Zero()}, {radius});
  body.material = material;
  body.mass = sphere_mass(radius, density);
  body.principal_moments = Eigen::Vector3d::Constant(0.4 * body.mass * radius * radius);
  body.position = position;
  body.velocity = velocity;
  return body;
}

// A clump template from sphere centres and diameters in units of D (template frame).
inline scene::ClumpTemplate clump_template(const std::vector<Eigen::Vector3d>& centres,
                                           const std::vector<double>& diameters, std::string name = "clump") {
  scene::ClumpTemplate t;
  t.name = std::move(name);
  for (std::size_t i = 0; i < centres.size(); ++i)
    t.spheres.push_back({{centres[i].x(), centres[i].y(), centres[i].z()}, diameters[i]});
  return t;
}

// Four equal spheres (diameter D/2) in a flat square of side D/2 in the template x-y plane:
// a clump that lies flat on a plane on four feet and cannot roll.
inline scene::ClumpTemplate flat_square_template() {
  const double a = 0.25;
  return clump_template({{-a, -a, 0.0}, {a, -a, 0.0}, {a, a, 0.0}, {-a, a, 0.0}}, {0.5, 0.5, 0.5, 0.5}, "square");
}

// Three unequal spheres off a line: three distinct principal moments.
inline scene::ClumpTemplate asymmetric_triplet_template() {
  return clump_template({{-0.3, 0.0, 0.0}, {0.25, 0.1, 0.0}, {0.05, 0.35, 0.1}}, {0.6, 0.45, 0.3}, "triplet");
}

// A clump of diameter D whose template origin sits at `origin` with the template frame turned by
// `template_orientation` (template -> space). Mass properties from clump::make_clump_shape
// (voxel: h = smallest sphere diameter / voxels_per_diameter; exact: one or two spheres only).
inline protocol::BodyDefinition clump(const scene::ClumpTemplate& t, double diameter, double density, int material,
                                      const Eigen::Vector3d& origin,
                                      const Eigen::Quaterniond& template_orientation = Eigen::Quaterniond::Identity(),
                                      scene::MassPropertiesMethod method = scene::MassPropertiesMethod::voxel,
                                      double voxels_per_diameter = 20.0) {
  double smallest = t.spheres.front().diameter;
  for (const auto& s : t.spheres) smallest = std::min(smallest, s.diameter);
  const clump::ClumpShape shape =
      clump::make_clump_shape(t, diameter, density, method, smallest * diameter / voxels_per_diameter);
  protocol::BodyDefinition body;
  body.set_spheres(shape.body_offsets, shape.radii);
  body.material = material;
  body.mass = shape.mass_properties.mass;
  body.principal_moments = shape.mass_properties.principal_moments;
  body.position = origin + template_orientation * shape.mass_properties.centre_of_mass;
  body.orientation = (template_orientation * shape.template_from_body).normalized();
  return body;
}

// A copy of `prototype` (a body built with its template origin at 0 and no turn) with its
// template origin at `origin` and its template frame turned by `turn`.
inline protocol::BodyDefinition placed(const protocol::BodyDefinition& prototype, const Eigen::Vector3d& origin,
                                       const Eigen::Quaterniond& turn) {
  protocol::BodyDefinition body = prototype;
  body.position = origin + turn * prototype.position;
  body.orientation = (turn * prototype.orientation).normalized();
  return body;
}

// A uniformly random rotation (four uniform components, normalised, rejected near zero).
inline Eigen::Quaterniond random_turn(clump::Random& random) {
  for (;;) {
    const Eigen::Quaterniond q(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1),
                               random.uniform(-1, 1));
    const double n = q.norm();
    if (n > 0.1 && n <= 1.0) return q.normalized();
  }
}

// Bodies on a jittered nx x ny x nz lattice starting at `low`: cycling through `kinds` (the
// prototypes of placed(); a sphere's diameter is drawn in [0.8, 1.2] x `sphere_diameter` when the
// kind is a single sphere), with random turns, velocities (components in [-speed, speed]) and
// angular velocities (in [-spin, spin]). Deterministic in `seed`.
struct LatticeOptions {
  int nx = 4, ny = 4, nz = 4;
  Eigen::Vector3d low = Eigen::Vector3d::Zero();  // m, first lattice site
  double spacing = 0.02;                          // m
  double jitter = 0.0;                            // m, each coordinate in [-jitter, jitter]
  double speed = 0.0;                             // m/s
  double spin = 0.0;                              // rad/s
  bool random_turns = true;                       // else every template frame is the space frame
  Eigen::Vector3d stretch = Eigen::Vector3d::Ones();  // spacing factors per axis
  std::uint64_t seed = 1;
};

inline void add_lattice(std::vector<protocol::BodyDefinition>& bodies,
                        const std::vector<protocol::BodyDefinition>& kinds, const LatticeOptions& o) {
  clump::Random random(o.seed);
  std::size_t next = 0;
  for (int k = 0; k < o.nz; ++k)
    for (int j = 0; j < o.ny; ++j)
      for (int i = 0; i < o.nx; ++i) {
        const Eigen::Vector3d site = o.low + o.spacing * Eigen::Vector3d(i, j, k).cwiseProduct(o.stretch) +
                                     Eigen::Vector3d(random.uniform(-o.jitter, o.jitter),
                                                     random.uniform(-o.jitter, o.jitter),
                                                     random.uniform(-o.jitter, o.jitter));
        const protocol::BodyDefinition& kind = kinds[next++ % kinds.size()];
        protocol::BodyDefinition body =
            placed(kind, site, o.random_turns ? random_turn(random) : Eigen::Quaterniond::Identity());
        if (kind.sphere_count() == 1) {
          // Polydisperse spheres: the same density, radius x [0.8, 1.2].
          const double factor = random.uniform(0.8, 1.2);
          body.set_spheres({body.sphere_offset(0)}, {body.sphere_radius(0) * factor});
          body.mass *= factor * factor * factor;
          body.principal_moments *= factor * factor * factor * factor * factor;
        }
        body.velocity = o.speed * Eigen::Vector3d(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
        body.angular_velocity =
            o.spin * Eigen::Vector3d(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
        bodies.push_back(body);
      }
}

// ---- walls ----

inline protocol::WallDefinition plane_wall(const Eigen::Vector3d& point, const Eigen::Vector3d& normal, int material,
                                           std::string name = "wall") {
  protocol::WallDefinition w;
  w.name = std::move(name);
  w.shape = protocol::WallShape::plane;
  w.material = material;
  w.point = point;
  w.normal = normal.normalized();
  // Any unit vector normal to `normal` (unused by planes, but kept valid).
  w.axis_u = normal.unitOrthogonal();
  return w;
}

// The six walls of the box [low, high], normals inwards.
inline void add_box(std::vector<protocol::WallDefinition>& walls, const Eigen::Vector3d& low,
                    const Eigen::Vector3d& high, int material) {
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d n = Eigen::Vector3d::Unit(axis);
    walls.push_back(plane_wall(low, n, material, "low"));
    walls.push_back(plane_wall(high, -n, material, "high"));
  }
}

// ---- numerics ----

// One thread; an explicit time step when given, else the engine's default fraction.
inline scene::DemNumerics numerics(std::optional<double> time_step = std::nullopt,
                                   scene::ContactLaw law = scene::ContactLaw::hertz_mindlin) {
  scene::DemNumerics n;
  n.time_step = time_step;
  n.contact_law = law;
  n.threads = 1;
  return n;
}

// ---- state ----

// FNV-1a over the bits of every double of the bodies' positions, orientations, velocities and
// angular velocities, in body order.
inline std::uint64_t state_hash(const protocol::Engine& engine) {
  std::uint64_t hash = 1469598103934665603ULL;
  auto add = [&](double value) {
    const auto bits = std::bit_cast<std::uint64_t>(value);
    for (int byte = 0; byte < 8; ++byte) {
      hash ^= (bits >> (8 * byte)) & 0xFFu;
      hash *= 1099511628211ULL;
    }
  };
  const protocol::BodyStateView s = engine.bodies();
  for (std::size_t b = 0; b < s.position.size(); ++b) {
    for (int i = 0; i < 3; ++i) add(s.position[b][i]);
    add(s.orientation[b].w());
    for (int i = 0; i < 3; ++i) add(s.orientation[b].vec()[i]);
    for (int i = 0; i < 3; ++i) add(s.velocity[b][i]);
    for (int i = 0; i < 3; ++i) add(s.angular_velocity[b][i]);
  }
  return hash;
}

// The pair slots' contact state a slot, in slot order (the engine holds a record only for a
// contact in force, contact_records.h): in contact (1, else 0), spring and force, zeros out of
// contact.
struct PairSlotStates {
  std::vector<std::uint8_t> touching;
  std::vector<Eigen::Vector3d> spring;  // m
  std::vector<Eigen::Vector3d> force;   // N, on sphere b
};
inline PairSlotStates pair_slot_states(const DemData& data) {
  PairSlotStates states;
  for (std::size_t p = 0; p < data.pairs.size(); ++p) {
    const bool touching = pair_in_contact(data, static_cast<std::int64_t>(p));
    states.touching.push_back(touching ? 1 : 0);
    states.spring.push_back(touching ? pair_spring(data, static_cast<std::int64_t>(p)) : Eigen::Vector3d::Zero());
    states.force.push_back(touching ? pair_output(data, static_cast<std::int64_t>(p)).force : Eigen::Vector3d::Zero());
  }
  return states;
}

// Contacts made and broken between consecutive steps on the same lists (a rebuild renumbers the
// slots, so a step after one is not compared): call after every step.
struct ContactChanges {
  std::int64_t made = 0;
  std::int64_t broken = 0;
  std::vector<std::uint8_t> was_touching;
  std::vector<ContactSlot> last_pairs;

  void observe(const DemData& data) {
    const std::vector<std::uint8_t> touching = pair_slot_states(data).touching;
    if (last_pairs.size() == data.pairs.size() &&
        std::equal(last_pairs.begin(), last_pairs.end(), data.pairs.begin(),
                   [](const ContactSlot& l, const ContactSlot& r) { return l.a == r.a && l.b == r.b; }))
      for (std::size_t p = 0; p < data.pairs.size(); ++p) {
        made += !was_touching[p] && touching[p];
        broken += was_touching[p] && !touching[p];
      }
    was_touching = touching;
    last_pairs = data.pairs;
  }
};

inline double kinetic_energy(const DemEngine& engine) {
  const DemModel& model = engine.model();
  const protocol::BodyStateView s = engine.bodies();
  double energy = 0.0;
  for (std::size_t b = 0; b < s.position.size(); ++b) {
    const Eigen::Vector3d body_w = s.orientation[b].conjugate() * s.angular_velocity[b];
    energy += 0.5 * model.body_mass[b] * s.velocity[b].squaredNorm() + rotational_energy(body_w, model.body_inertia[b]);
  }
  return energy;
}

// ---- Hertz's impact, closed forms (Johnson, Contact Mechanics, ch. 11) ----

struct HertzImpact {
  double peak_overlap;  // m: (15 m* v^2 / (16 E* sqrt(R*)))^(2/5)
  double peak_force;    // N: 4/3 E* sqrt(R*) d_max^(3/2)
  double duration;      // s: 2.9432 d_max / v (2 int_0^1 dx / sqrt(1 - x^(5/2)) = 2.9432)
};

inline HertzImpact hertz_impact(double effective_modulus, double effective_radius, double effective_mass,
                                double speed) {
  HertzImpact h;
  h.peak_overlap = std::pow(15.0 * effective_mass * speed * speed /
                                (16.0 * effective_modulus * std::sqrt(effective_radius)),
                            0.4);
  h.peak_force = 4.0 / 3.0 * effective_modulus * std::sqrt(effective_radius) * std::pow(h.peak_overlap, 1.5);
  h.duration = 2.9432 * h.peak_overlap / speed;
  return h;
}

inline double relative_error(double measured, double expected) { return std::abs(measured - expected) / std::abs(expected); }

// columns x columns x layers flat square clumps of D = 1 cm, stacked so that their spheres form a
// simple cubic lattice compressed by 0.1 % of D (every neighbour touches), with random velocities
// and spins (seed 3), in a box, under gravity, mu = 0.5, e = 0.5: contacts, springs and wall
// contacts all hold history.
inline protocol::WorldDefinition clump_lattice_box(int columns, int layers) {
  const double size = 0.01;
  protocol::WorldDefinition world;
  world.materials = {elastic_material(1.0e7), rigid_material()};
  world.interactions = {interaction(0, 0, 0.5, 0.5), interaction(0, 1, 0.5, 0.5)};
  const std::vector<protocol::BodyDefinition> kinds = {
      clump(flat_square_template(), size, 2500.0, 0, Eigen::Vector3d::Zero())};
  LatticeOptions lattice;
  lattice.nx = lattice.ny = columns;
  lattice.nz = layers;
  lattice.spacing = 0.999 * size;
  lattice.stretch = {1.0, 1.0, 0.5};
  lattice.low = Eigen::Vector3d::Constant(0.5 * size);
  lattice.low.z() = 0.25 * size;
  lattice.random_turns = false;
  lattice.speed = 0.1;
  lattice.spin = 10.0;
  lattice.seed = 3;
  add_lattice(world.bodies, kinds, lattice);
  const double width = (columns + 0.5) * size;
  add_box(world.walls, Eigen::Vector3d::Zero(), {width, width, 4.0 * size}, 1);
  return world;
}

}  // namespace shearbox::dem::testing
