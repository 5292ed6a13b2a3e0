#include "bullet/bullet_engine.h"

#include <btBulletDynamicsCommon.h>
#include <BulletCollision/CollisionDispatch/btSimulationIslandManager.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "bullet/bullet_units.h"
#include "bullet/soft_contact.h"
#include "bullet/sphere_set_algorithm.h"
#include "core/contact_parameters.h"
#include "core/restitution_damping.h"
#include "core/state_fields.h"

namespace shearbox::bullet {
namespace {

btScalar bt(double value) { return static_cast<btScalar>(value); }
btVector3 to_bt(const Eigen::Vector3d& v, double unit) { return {bt(v.x() / unit), bt(v.y() / unit), bt(v.z() / unit)}; }
Eigen::Vector3d from_bt(const btVector3& v, double unit) {
  return {static_cast<double>(v.x()) * unit, static_cast<double>(v.y()) * unit, static_cast<double>(v.z()) * unit};
}

// Half the thickness of a panel's box, in units of D. Only its front face touches particles;
// half a diameter keeps a fast particle from crossing it in one step.
constexpr double kPanelHalfThickness = 0.25;
// Collision margin of the panel boxes, units of D (Bullet's 0.04 is 4 % of a grain here). The
// sphere-box algorithm uses the exact box (half extents with margin), so this only rounds the
// box's edges for the GJK fallback; 1 % of D.
constexpr double kPanelMargin = 0.01;
// Rigid contacts: a point approaching faster than this is an impact, slower a resting contact
// (Bullet's m_restitutionVelocityThreshold, 0.2 m/s for metre bodies), in units of sqrt(g D).
// An impact gets the requested restitution and no positional correction; a resting contact gets
// no restitution and Baumgarte's correction. Under a load thousands of times a grain's weight
// the projected Gauss-Seidel leaves residual contact speeds of ~0.1-0.5 sqrt(g D) every step:
// with a threshold below them (0.05 before) every loaded contact bounced and the packing
// compacted as a tapped one (docs/bullet.md, "Rigid contacts that hold the load"). One sqrt(g D)
// is the speed of a fall from D / 2: the elementary impacts (0.5 m/s, 2.2 sqrt(g D) for a 5 mm
// grain) keep their restitution.
constexpr double kRestitutionVelocityThreshold = 1.0;
// Bullet's cap on the Baumgarte correction velocity (m_maxErrorReduction, 20 m/s), units of sqrt(g D).
constexpr double kMaxErrorReduction = 20.0;

// Contact processing threshold of every object, units of D: the solver takes only points at
// most this far apart. The sphere-box and sphere-plane algorithms add (speculative) points as
// soon as the gap is below the manifold's breaking threshold (Bullet's 0.02 x the bounding
// radius, 0.01 D for a grain) and the solver lets such a gap close at gap/dt only: a sphere
// approaching at v with v dt below 0.01 D is slowed before it touches and loses its rebound
// (measured: e = 0 for every e at dt = 1e-5 s). With 0, a contact acts from touch on, as
// sphere-sphere contacts do; the breaking threshold keeps its default, so the points persist
// (warm starting) while they touch.
constexpr double kContactProcessingThreshold = 0.0;

// The solver took the points that touch (distance <= kContactProcessingThreshold = 0); the
// others hold a stale impulse.
bool solved(const btManifoldPoint& cp) { return cp.getDistance() <= bt(kContactProcessingThreshold); }

// A collision object's tags: user pointer = the engine's Impl, user index = material,
// user index 2 = body index (>= 0) or ~wall (< 0).
constexpr int wall_tag(int wall) { return ~wall; }

}  // namespace

struct BulletEngine::Impl {
  struct PairConstants {
    double friction = 0.0;
    double restitution = 0.0;
    double effective_modulus = 0.0;  // E*, scaled stress units
    double damping = 0.0;            // eta of the DEM's linear law (restitution_damping.h)
  };

  BulletUnits units;
  scene::BulletNumerics numerics;
  double time_step_si = 0.0;  // s
  double time_step = 0.0;     // units of sqrt(D/g)
  bool soft = false;

  std::unique_ptr<btDefaultCollisionConfiguration> configuration;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<SphereSetAlgorithms> sphere_sets;  // clump pairs tested child by child (sphere_set_algorithm.h)
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver;
  std::unique_ptr<btDiscreteDynamicsWorld> world;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;  // every shape, owned here

  // Particles (cold: built once).
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  std::vector<btCompoundShape*> compounds;           // [body], nullptr for a single sphere
  std::vector<std::vector<btSphereShape*>> spheres;  // [body][child]
  std::vector<std::vector<double>> defined_radius;   // [body][child], units of D, full size
  std::vector<std::vector<btVector3>> defined_offset;
  std::vector<double> body_mass;        // scaled
  std::vector<double> smallest_radius;  // m, full size (for the runaway check)
  std::int64_t sphere_total = 0;
  double size_scale = 1.0;

  // Particle state in SI, refreshed after every step (the view of bodies()).
  std::vector<Eigen::Vector3d> position, velocity, angular_velocity;
  std::vector<Eigen::Quaterniond> orientation;
  std::vector<Eigen::Vector3d> external_force;  // N

  // Walls.
  std::vector<std::unique_ptr<btRigidBody>> walls;
  std::vector<btQuaternion> wall_rotation;      // shape frame -> space
  std::vector<btVector3> wall_shape_offset;     // shape origin - wall point, units of D
  std::vector<Eigen::Vector3d> wall_point;      // m
  std::vector<Eigen::Vector3d> wall_velocity;   // m/s
  std::vector<Eigen::Vector3d> wall_force;      // N, of the particles on the wall, last step
  std::vector<bool> wall_floating;              // a dynamic body (float_wall), else static or kinematic
  std::vector<double> wall_load;                // N, downward, on a floating wall

  int material_count = 0;
  std::vector<PairConstants> pairs;  // [a * material_count + b]

  std::vector<SoftContactCheck> soft_checks;
  std::vector<SoftContactCheck> check_soft_contacts(const protocol::WorldDefinition& definition) const;

  std::int64_t steps = 0;
  protocol::ContactStatistics statistics;
  std::vector<double> overlap_ratios;  // of the contacts in force after the last step

  const PairConstants& pair(int a, int b) const { return pairs[static_cast<std::size_t>(a * material_count + b)]; }

  // Centre (units of D) of the sphere of a body that a manifold point names (child -1: a single sphere).
  btVector3 sphere_centre(int body, int child) const {
    const auto b = static_cast<std::size_t>(body);
    const btTransform& pose = bodies[b]->getCenterOfMassTransform();
    if (!compounds[b] || child < 0 || child >= compounds[b]->getNumChildShapes()) return pose.getOrigin();
    return pose * compounds[b]->getChildTransform(child).getOrigin();
  }

  // Radius (units of D) of the sphere of a body that a manifold point names, or +inf for a wall.
  double point_radius(int tag, int child) const {
    if (tag < 0) return std::numeric_limits<double>::infinity();
    const auto& list = spheres[static_cast<std::size_t>(tag)];
    if (child >= 0 && child < static_cast<int>(list.size())) return static_cast<double>(list[static_cast<std::size_t>(child)]->getRadius());
    double smallest = std::numeric_limits<double>::infinity();
    for (const btSphereShape* s : list) smallest = std::min(smallest, static_cast<double>(s->getRadius()));
    return smallest;
  }

  // Per-pair friction and restitution (and the soft contact's spring and dashpot) on every
  // contact point Bullet adds or refreshes: gContactAddedCallback with CF_CUSTOM_MATERIAL_CALLBACK
  // on every object, so Bullet's product rule never applies.
  void combine(btManifoldPoint& cp, const btCollisionObjectWrapper* w0, const btCollisionObjectWrapper* w1) const {
    const btCollisionObject* o0 = w0->getCollisionObject();
    const btCollisionObject* o1 = w1->getCollisionObject();
    const PairConstants& c = pair(o0->getUserIndex(), o1->getUserIndex());
    cp.m_combinedFriction = bt(c.friction);
    cp.m_combinedRollingFriction = 0;
    cp.m_combinedSpinningFriction = 0;
    if (!soft) {
      cp.m_combinedRestitution = bt(c.restitution);
      // Without split impulse Baumgarte's correction erp d / dt joins the impact's velocity
      // target e v: a drop rebounded at e + 0.11 (erp 0.2). An impact's first penetration is
      // therefore left to the steps after it, when the point rests.
      if (-normal_speed(cp, o0, o1) >= kRestitutionVelocityThreshold) {
        cp.m_contactERP = 0;
        cp.m_contactPointFlags |= BT_CONTACT_FLAG_HAS_CONTACT_ERP;
      }
      return;
    }
    // Soft: the restitution comes from the dashpot, not from Bullet's velocity target.
    cp.m_combinedRestitution = 0;
    auto radius = [](const btCollisionObjectWrapper* w) {
      const btCollisionShape* shape = w->getCollisionShape();
      return shape->getShapeType() == SPHERE_SHAPE_PROXYTYPE
                 ? static_cast<double>(static_cast<const btSphereShape*>(shape)->getRadius())
                 : 0.0;
    };
    const double r0 = radius(w0), r1 = radius(w1);
    const bool two_spheres = r0 > 0.0 && r1 > 0.0;
    const double effective_radius = two_spheres ? r0 * r1 / (r0 + r1) : std::max(r0, r1);
    const double smaller_radius = two_spheres ? std::min(r0, r1) : std::max(r0, r1);
    // The true effective mass along the normal at the contact point, rotational inertia included:
    // 1/m* = sum over the two bodies of 1/m + (r x n) . I^-1 (r x n) (0 for a wall).
    const btVector3& n = cp.m_normalWorldOnB;
    const double inverse_mass = impulse_denominator(o0, cp.getPositionWorldOnA(), n) +
                                impulse_denominator(o1, cp.getPositionWorldOnB(), n);
    // The DEM's linear law (core/contact_parameters.h): k = 2 E* sqrt(R* d_ref), d_ref = reference_overlap * r.
    const double stiffness =
        core::linear_normal_stiffness(c.effective_modulus, effective_radius, numerics.reference_overlap, smaller_radius);
    cp.m_combinedContactStiffness1 = bt(stiffness);
    cp.m_combinedContactDamping1 = bt(soft_contact_damping(stiffness, 1.0 / inverse_mass, c.damping, time_step));
    cp.m_contactPointFlags |= BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING;
  }

  // n . (v_A - v_B) at the point before the solve (negative: approaching), units of sqrt(g D).
  static double normal_speed(const btManifoldPoint& cp, const btCollisionObject* o0, const btCollisionObject* o1) {
    auto point_velocity = [](const btCollisionObject* object, const btVector3& point) {
      const btRigidBody* body = btRigidBody::upcast(object);
      return body ? body->getVelocityInLocalPoint(point - body->getCenterOfMassPosition()) : btVector3(0, 0, 0);
    };
    return static_cast<double>(cp.m_normalWorldOnB.dot(point_velocity(o0, cp.getPositionWorldOnA()) -
                                                       point_velocity(o1, cp.getPositionWorldOnB())));
  }

  static double impulse_denominator(const btCollisionObject* object, const btVector3& point, const btVector3& normal) {
    const btRigidBody* body = btRigidBody::upcast(object);
    return body ? static_cast<double>(body->computeImpulseDenominator(point, normal)) : 0.0;
  }

  static bool contact_added(btManifoldPoint& cp, const btCollisionObjectWrapper* w0, int, int,
                            const btCollisionObjectWrapper* w1, int, int) {
    const auto* impl = static_cast<const Impl*>(w0->getCollisionObject()->getUserPointer());
    if (impl == nullptr || impl != w1->getCollisionObject()->getUserPointer()) return false;
    impl->combine(cp, w0, w1);
    return true;
  }

  btTransform wall_transform(std::size_t w) const {
    return btTransform(wall_rotation[w], to_bt(wall_point[w], units.length) + wall_shape_offset[w]);
  }

  // A wall that moves must be kinematic so that Bullet gives it a velocity (friction sees the
  // motion); until then it is static.
  void make_kinematic(std::size_t w) {
    btRigidBody& body = *walls[w];
    if (body.isKinematicObject()) return;
    body.setCollisionFlags((body.getCollisionFlags() & ~btCollisionObject::CF_STATIC_OBJECT) |
                           btCollisionObject::CF_KINEMATIC_OBJECT);
    body.setActivationState(DISABLE_DEACTIVATION);
  }

  // Walls never touch one another: they are added in Bullet's static group with a mask that
  // leaves the static group out (what Bullet gives static and kinematic bodies), whatever they
  // are now, so a floating plate does not meet the side panels.
  void add_wall(std::size_t w) {
    world->addRigidBody(walls[w].get(), btBroadphaseProxy::StaticFilter,
                        btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
  }

  // A floating wall (float_wall): a dynamic body of mass `mass` (scaled) that translates along z
  // only and does not turn, starting at the velocity it was prescribed; gravity from the world.
  void make_floating(std::size_t w, double mass) {
    btRigidBody& body = *walls[w];
    world->removeRigidBody(&body);
    body.setCollisionFlags(body.getCollisionFlags() &
                           ~(btCollisionObject::CF_STATIC_OBJECT | btCollisionObject::CF_KINEMATIC_OBJECT));
    body.setMassProps(bt(mass), btVector3(0, 0, 0));
    body.setLinearFactor(btVector3(0, 0, 1));
    body.setAngularFactor(btVector3(0, 0, 0));
    body.updateInertiaTensor();
    body.setLinearVelocity(btVector3(0, 0, bt(wall_velocity[w].z() / units.velocity())));
    body.setAngularVelocity(btVector3(0, 0, 0));
    add_wall(w);  // a dynamic body takes the world's gravity here
    body.setActivationState(DISABLE_DEACTIVATION);
    wall_floating[w] = true;
  }

  // Back to prescribed motion (kinematic) from a floating wall.
  void end_floating(std::size_t w) {
    btRigidBody& body = *walls[w];
    world->removeRigidBody(&body);
    body.setMassProps(0, btVector3(0, 0, 0));
    body.setLinearFactor(btVector3(1, 1, 1));
    body.setLinearVelocity(btVector3(0, 0, 0));
    body.setCollisionFlags(body.getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    add_wall(w);
    body.setActivationState(DISABLE_DEACTIVATION);
    wall_floating[w] = false;
  }

  void read_state() {
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const btRigidBody& body = *bodies[b];
      const btTransform& t = body.getCenterOfMassTransform();
      position[b] = from_bt(t.getOrigin(), units.length);
      const btQuaternion q = t.getRotation();
      orientation[b] = Eigen::Quaterniond(static_cast<double>(q.w()), static_cast<double>(q.x()),
                                          static_cast<double>(q.y()), static_cast<double>(q.z()));
      velocity[b] = from_bt(body.getLinearVelocity(), units.velocity());
      angular_velocity[b] = from_bt(body.getAngularVelocity(), units.angular_velocity());
    }
    for (std::size_t w = 0; w < walls.size(); ++w) {
      if (!wall_floating[w]) continue;
      wall_point[w] = from_bt(walls[w]->getCenterOfMassTransform().getOrigin() - wall_shape_offset[w], units.length);
      wall_velocity[w] = from_bt(walls[w]->getLinearVelocity(), units.velocity());
    }
  }

  // Wall forces and contact statistics from the solved points of the step just taken.
  void read_contacts() {
    for (auto& f : wall_force) f.setZero();
    statistics = {};
    overlap_ratios.clear();
    const double to_force = units.impulse() / time_step_si;
    const int manifold_count = dispatcher->getNumManifolds();
    for (int m = 0; m < manifold_count; ++m) {
      const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
      const int tag0 = manifold->getBody0()->getUserIndex2();
      const int tag1 = manifold->getBody1()->getUserIndex2();
      for (int p = 0; p < manifold->getNumContacts(); ++p) {
        const btManifoldPoint& cp = manifold->getContactPoint(p);
        const double depth = -static_cast<double>(cp.getDistance());
        if (!solved(cp)) continue;
        const double smaller = std::min(point_radius(tag0, cp.m_index0), point_radius(tag1, cp.m_index1));
        const double ratio = std::max(depth, 0.0) / smaller;
        ++statistics.contact_count;
        if (tag0 >= 0 && tag1 >= 0) ++statistics.particle_contact_count;
        statistics.max_overlap_ratio = std::max(statistics.max_overlap_ratio, ratio);
        overlap_ratios.push_back(ratio);
        if (tag0 >= 0 && tag1 >= 0) continue;
        // The impulse on body 0: normal (normalWorldOnB points from B to A) and the two
        // friction rows, as the solver applied them (contactNormal1 = direction for body A).
        const btVector3 impulse = cp.m_normalWorldOnB * cp.getAppliedImpulse() +
                                  cp.m_lateralFrictionDir1 * cp.m_appliedImpulseLateral1 +
                                  cp.m_lateralFrictionDir2 * cp.m_appliedImpulseLateral2;
        const Eigen::Vector3d force = from_bt(impulse, to_force);
        if (tag0 < 0) wall_force[static_cast<std::size_t>(~tag0)] += force;
        if (tag1 < 0) wall_force[static_cast<std::size_t>(~tag1)] -= force;
      }
    }
  }

  protocol::StepFaults faults() const {
    protocol::StepFaults faults;
    faults.step = steps;
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const double travel = velocity[b].norm() * time_step_si;
      if (travel < smallest_radius[b] * size_scale && std::isfinite(angular_velocity[b].squaredNorm()) &&
          std::isfinite(position[b].squaredNorm()))
        continue;
      std::ostringstream what;
      what << "numerical failure at step " << steps << ": body " << b << " has velocity ("
           << velocity[b].transpose() << ") m/s, angular velocity (" << angular_velocity[b].transpose()
           << ") rad/s: NaN or runaway (moves more than its smallest radius in one step of " << time_step_si
           << " s)";
      const bool finite = std::isfinite(velocity[b].squaredNorm()) && std::isfinite(angular_velocity[b].squaredNorm()) &&
                          std::isfinite(position[b].squaredNorm());
      (finite ? faults.runaway : faults.non_finite) = true;
      faults.body = static_cast<std::int64_t>(b);
      faults.message = what.str();
      return faults;
    }
    if (statistics.max_overlap_ratio >= 1.0) {
      std::ostringstream what;
      what << "numerical failure at step " << steps << ": a contact overlaps by " << statistics.max_overlap_ratio
           << " of the smaller radius (bound 1)";
      faults.overlap_beyond_bound = true;
      faults.message = what.str();
    }
    return faults;
  }
};


// ---------------------------------------------------------------------------------------------

namespace {

// The stiffest soft contact a material's particles can make: per sphere of every body, the
// largest inverse effective mass at a point of its surface, 1/m + max over unit u of
// (c x u) . I^-1 (c x u) (c the sphere's centre from the centre of mass: the point c + r u has
// the lever arm c x u about the normal u), the largest eigenvalue of [c]x^T I^-1 [c]x.
struct StiffestSphere {
  double radius = 0.0;            // units of D
  double inverse_mass = 0.0;      // units of 1 / (rho D^3)
  bool present = false;
  int bodies = 0;                 // of the material
};

}  // namespace

std::vector<SoftContactCheck> BulletEngine::Impl::check_soft_contacts(const protocol::WorldDefinition& definition) const {
  const Impl& m = *this;
  const std::size_t materials = definition.materials.size();
  std::vector<StiffestSphere> stiffest(materials);
  // The "stiffest" sphere: largest omega^2 of its contact with a rigid plane, k(r) w.
  auto omega_squared_on_plane = [&](const StiffestSphere& s, const Impl::PairConstants& c) {
    return core::linear_normal_stiffness(c.effective_modulus, s.radius, m.numerics.reference_overlap, s.radius) * s.inverse_mass;
  };
  for (std::size_t b = 0; b < definition.bodies.size(); ++b) {
    const protocol::BodyDefinition& def = definition.bodies[b];
    const auto material = static_cast<std::size_t>(def.material);
    const Eigen::Vector3d inverse_inertia = (def.principal_moments / m.units.inertia()).cwiseInverse();
    const Impl::PairConstants& self = m.pair(def.material, def.material);
    for (std::size_t s = 0; s < def.sphere_count(); ++s) {
      const Eigen::Vector3d c = def.sphere_offset(s) / m.units.length;
      Eigen::Matrix3d cross;
      cross << 0, -c.z(), c.y(), c.z(), 0, -c.x(), -c.y(), c.x(), 0;
      const Eigen::Matrix3d lever = cross.transpose() * inverse_inertia.asDiagonal() * cross;
      const StiffestSphere candidate{def.sphere_radius(s) / m.units.length,
                                     m.units.mass / def.mass + Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(lever).eigenvalues().maxCoeff(),
                                     true, stiffest[material].bodies};
      if (!stiffest[material].present || omega_squared_on_plane(candidate, self) > omega_squared_on_plane(stiffest[material], self))
        stiffest[material] = candidate;
    }
    ++stiffest[material].bodies;
  }
  std::vector<bool> wall_material(materials, false);
  for (const auto& wall : definition.walls) wall_material[static_cast<std::size_t>(wall.material)] = true;

  std::vector<SoftContactCheck> checks;
  for (const auto& in : definition.interactions) {
    const Impl::PairConstants& c = m.pair(in.material_a, in.material_b);
    const StiffestSphere& a = stiffest[static_cast<std::size_t>(in.material_a)];
    const StiffestSphere& b = stiffest[static_cast<std::size_t>(in.material_b)];
    double omega_squared = 0.0;
    if (a.present && b.present && (in.material_a != in.material_b || a.bodies > 1)) {
      const double effective_radius = a.radius * b.radius / (a.radius + b.radius);
      omega_squared = core::linear_normal_stiffness(c.effective_modulus, effective_radius, m.numerics.reference_overlap,
                                                    std::min(a.radius, b.radius)) * (a.inverse_mass + b.inverse_mass);
    }
    if (a.present && wall_material[static_cast<std::size_t>(in.material_b)])
      omega_squared = std::max(omega_squared, omega_squared_on_plane(a, c));
    if (b.present && wall_material[static_cast<std::size_t>(in.material_a)])
      omega_squared = std::max(omega_squared, omega_squared_on_plane(b, c));
    if (!(omega_squared > 0.0)) continue;
    SoftContactCheck check;
    check.material_a = definition.materials[static_cast<std::size_t>(in.material_a)].name;
    check.material_b = definition.materials[static_cast<std::size_t>(in.material_b)].name;
    check.requested_restitution = in.restitution;
    check.omega_step = std::sqrt(omega_squared) * m.time_step;
    if (gives_restitution(c.damping, check.omega_step, in.restitution, kSoftRestitutionTolerance)) continue;
    const SoftRestitution given = soft_contact_restitution(c.damping, check.omega_step);
    check.given_restitution = given.mean;
    check.given_lowest = given.lowest;
    check.given_highest = given.highest;
    const double omega_step = largest_omega_step(c.damping, in.restitution, kSoftRestitutionTolerance);
    check.largest_time_step = omega_step / std::sqrt(omega_squared) * m.units.time;
    checks.push_back(check);
  }
  return checks;
}

std::string soft_contact_warning(const SoftContactCheck& check, double time_step) {
  std::ostringstream text;
  text << "warning: /numerics/bullet/time_step: soft contacts between '" << check.material_a << "' and '"
       << check.material_b << "' give a restitution of " << std::setprecision(3) << check.given_restitution
       << " (" << check.given_lowest << " to " << check.given_highest
       << " by where in a step the contact begins), not the requested " << check.requested_restitution << ", at time_step " << time_step
       << " s (omega dt = " << check.omega_step << " at the stiffest contact); ";
  if (check.largest_time_step > 0.0)
    text << "time_step <= " << check.largest_time_step << " s would give it within "
         << 100.0 * kSoftRestitutionTolerance << " %";
  else
    text << "no time step gives it within " << 100.0 * kSoftRestitutionTolerance << " %";
  return text.str();
}

// ---------------------------------------------------------------------------------------------

BulletAbiCheck bullet_abi_check() {
  BulletAbiCheck check;
  check.adapter_scalar_size = sizeof(btScalar);
  btSphereShape shape(1);
  btRigidBody body(2, nullptr, &shape, btVector3(1, 1, 1));
  check.inverse_mass_of_mass_2 = static_cast<double>(body.getInvMass());
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher(&configuration);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &configuration);
  world.setGravity(btVector3(0, 0, bt(-9.81)));
  check.gravity_z_read_back = static_cast<double>(world.getGravity().z());
  return check;
}

std::size_t bullet_scalar_size() { return sizeof(btScalar); }

BulletEngine::BulletEngine(const protocol::WorldDefinition& world, const scene::BulletNumerics& numerics)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  // A BT_USE_DOUBLE_PRECISION that differs from the library's shifts every member of Bullet's
  // classes: the library then reads other numbers than the adapter wrote. Checked once per engine.
  const BulletAbiCheck abi = bullet_abi_check();
  if (abi.inverse_mass_of_mass_2 != 0.5 || std::abs(abi.gravity_z_read_back + 9.81) > 1e-6)
    throw std::runtime_error("Bullet ABI mismatch: the adapter was compiled with a " +
                             std::to_string(8 * abi.adapter_scalar_size) +
                             "-bit btScalar that the linked Bullet library does not use (a body of mass 2 reports an "
                             "inverse mass of " + std::to_string(abi.inverse_mass_of_mass_2) + ", not 0.5)");
  if (world.bodies.empty()) throw std::invalid_argument("the Bullet engine needs at least one body");
  protocol::check_bodies(world);
  if (!(numerics.time_step > 0.0)) throw std::invalid_argument("/numerics/bullet/time_step: must be > 0");
  if (numerics.friction_directions != 1 && numerics.friction_directions != 2)
    throw std::invalid_argument("/numerics/bullet/friction_directions: must be 1 or 2");
  m.numerics = numerics;
  m.soft = numerics.contact == scene::BulletContact::soft;

  // ---- units: D = median sphere diameter, sqrt(D/g), rho D^3 ----
  std::vector<double> diameters;
  for (const auto& body : world.bodies)
    for (std::size_t s = 0; s < body.sphere_count(); ++s) diameters.push_back(2.0 * body.sphere_radius(s));
  std::sort(diameters.begin(), diameters.end());
  const std::size_t n = diameters.size();
  const double median = n % 2 == 1 ? diameters[n / 2] : 0.5 * (diameters[n / 2 - 1] + diameters[n / 2]);
  const auto& first_material = world.materials.at(static_cast<std::size_t>(world.bodies.front().material));
  const double density = first_material.density > 0.0 ? first_material.density : 1.0;
  m.units = BulletUnits::make(median, world.gravity.norm(), density);
  m.time_step_si = numerics.time_step;
  m.time_step = numerics.time_step / m.units.time;

  // ---- materials: the pair table ----
  m.material_count = static_cast<int>(world.materials.size());
  m.pairs.assign(world.materials.size() * world.materials.size(), {});
  auto compliance = [&](int i) { return core::normal_compliance(world.materials[static_cast<std::size_t>(i)]); };
  for (const auto& in : world.interactions) {
    Impl::PairConstants c;
    c.friction = in.friction;
    c.restitution = in.restitution;
    const double sum = compliance(in.material_a) + compliance(in.material_b);
    c.effective_modulus = sum > 0.0 ? 1.0 / sum / m.units.stress() : 0.0;
    if (m.soft) c.damping = core::damping_for_restitution(scene::ContactLaw::linear, in.restitution);
    m.pairs[static_cast<std::size_t>(in.material_a * m.material_count + in.material_b)] = c;
    m.pairs[static_cast<std::size_t>(in.material_b * m.material_count + in.material_a)] = c;
  }

  // ---- the world ----
  m.configuration = std::make_unique<btDefaultCollisionConfiguration>();
  m.dispatcher = std::make_unique<btCollisionDispatcher>(m.configuration.get());
  m.sphere_sets = std::make_unique<SphereSetAlgorithms>(*m.dispatcher);
  m.broadphase = std::make_unique<btDbvtBroadphase>();
  m.solver = std::make_unique<btSequentialImpulseConstraintSolver>();
  m.world = std::make_unique<btDiscreteDynamicsWorld>(m.dispatcher.get(), m.broadphase.get(), m.solver.get(),
                                                      m.configuration.get());
  m.world->setGravity(to_bt(world.gravity, m.units.acceleration()));
  gContactAddedCallback = &Impl::contact_added;
  // One island for the whole packing: the solver's sweeps are the same, without the cost of
  // splitting (a loaded packing is one island anyway).
  m.world->getSimulationIslandManager()->setSplitIslands(false);

  btContactSolverInfo& info = m.world->getSolverInfo();
  info.m_numIterations = numerics.solver_iterations;
  // Warm starting stays on: Bullet writes the applied impulses back to the manifold points only
  // then (the wall forces read them). "No warm starting" is a factor of 0.
  info.m_solverMode = SOLVER_USE_WARMSTARTING | SOLVER_SIMD;  // never SOLVER_RANDMIZE_ORDER
  if (numerics.friction_directions == 2) info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
  if (!numerics.velocity_dependent_friction_direction)
    info.m_solverMode |= SOLVER_DISABLE_VELOCITY_DEPENDENT_FRICTION_DIRECTION;
  info.m_warmstartingFactor = bt(numerics.warm_start_factor);
  info.m_erp = bt(numerics.erp);   // Baumgarte (positional error in the velocities)
  info.m_erp2 = bt(numerics.erp);  // split impulse (positional error apart)
  // Soft contacts need the spring in the velocities: the split impulse would move it into
  // pseudo-velocities that carry no force.
  info.m_splitImpulse = numerics.split_impulse && !m.soft ? 1 : 0;
  // Bullet splits only penetrations deeper than |threshold| (-0.04 m by default) and corrects the
  // shallower ones by Baumgarte, which adds energy. Every penetration is split: threshold 0.
  info.m_splitImpulsePenetrationThreshold = 0;
  info.m_restitutionVelocityThreshold = bt(kRestitutionVelocityThreshold);
  info.m_maxErrorReduction = bt(kMaxErrorReduction);
  info.m_linearSlop = 0;
  info.m_globalCfm = 0;
  info.m_leastSquaresResidualThreshold = 0;  // every iteration runs: a fixed amount of work

  // ---- particles ----
  const std::size_t body_count = world.bodies.size();
  m.position.resize(body_count);
  m.velocity.resize(body_count);
  m.angular_velocity.resize(body_count);
  m.orientation.resize(body_count);
  m.external_force.assign(body_count, Eigen::Vector3d::Zero());
  for (std::size_t b = 0; b < body_count; ++b) {
    const protocol::BodyDefinition& def = world.bodies[b];
    std::vector<btSphereShape*> children;
    std::vector<double> radii;
    std::vector<btVector3> offsets;
    btCollisionShape* shape = nullptr;
    btCompoundShape* compound = nullptr;
    double smallest = std::numeric_limits<double>::infinity();
    for (std::size_t s = 0; s < def.sphere_count(); ++s) {
      const double r = def.sphere_radius(s) / m.units.length;
      auto sphere = std::make_unique<btSphereShape>(bt(r));
      children.push_back(sphere.get());
      radii.push_back(r);
      offsets.push_back(to_bt(def.sphere_offset(s), m.units.length));
      smallest = std::min(smallest, def.sphere_radius(s));
      m.shapes.push_back(std::move(sphere));
    }
    if (children.size() == 1 && def.sphere_offset(0).isZero()) {
      shape = children[0];
    } else {
      // Children at the body-frame offsets: the compound's frame is the principal frame.
      auto owned = std::make_unique<btCompoundShape>(false, static_cast<int>(children.size()));
      for (std::size_t s = 0; s < children.size(); ++s)
        owned->addChildShape(btTransform(btQuaternion::getIdentity(), offsets[s]), children[s]);
      compound = owned.get();
      shape = compound;
      m.shapes.push_back(std::move(owned));
    }
    const double mass = def.mass / m.units.mass;
    // The definition's principal moments, never calculateLocalInertia (a compound's is a box's).
    btRigidBody::btRigidBodyConstructionInfo construction(bt(mass), nullptr, shape,
                                                          to_bt(def.principal_moments, m.units.inertia()));
    const Eigen::Quaterniond q = def.orientation.normalized();
    construction.m_startWorldTransform =
        btTransform(btQuaternion(bt(q.x()), bt(q.y()), bt(q.z()), bt(q.w())), to_bt(def.position, m.units.length));
    construction.m_friction = 0;
    construction.m_restitution = 0;
    construction.m_linearDamping = 0;
    construction.m_angularDamping = 0;
    construction.m_linearSleepingThreshold = 0;
    construction.m_angularSleepingThreshold = 0;
    auto body = std::make_unique<btRigidBody>(construction);
    body->setLinearVelocity(to_bt(def.velocity, m.units.velocity()));
    body->setAngularVelocity(to_bt(def.angular_velocity, m.units.angular_velocity()));
    body->setActivationState(DISABLE_DEACTIVATION);
    body->setContactProcessingThreshold(bt(kContactProcessingThreshold));
    body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
    body->setUserPointer(impl_.get());
    body->setUserIndex(def.material);
    body->setUserIndex2(static_cast<int>(b));
    m.world->addRigidBody(body.get());
    m.bodies.push_back(std::move(body));
    m.compounds.push_back(compound);
    m.spheres.push_back(std::move(children));
    m.defined_radius.push_back(std::move(radii));
    m.defined_offset.push_back(std::move(offsets));
    m.body_mass.push_back(mass);
    m.smallest_radius.push_back(smallest);
    m.sphere_total += static_cast<std::int64_t>(def.sphere_count());
  }

  // ---- walls: planes as btStaticPlaneShape, panels as thin boxes behind their face ----
  for (std::size_t w = 0; w < world.walls.size(); ++w) {
    const protocol::WallDefinition& def = world.walls[w];
    const Eigen::Vector3d normal = def.normal.normalized();
    Eigen::Vector3d axis_u = def.axis_u - def.axis_u.dot(normal) * normal;
    axis_u = axis_u.squaredNorm() > 0.0 ? axis_u.normalized() : normal.unitOrthogonal();
    Eigen::Matrix3d frame;  // shape frame -> space: x = u, y = v = n x u, z = n
    frame.col(0) = axis_u;
    frame.col(1) = normal.cross(axis_u);
    frame.col(2) = normal;
    const Eigen::Quaterniond q(frame);
    std::unique_ptr<btCollisionShape> shape;
    btVector3 offset(0, 0, 0);
    if (def.shape == protocol::WallShape::plane) {
      shape = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0);
    } else {
      auto box = std::make_unique<btBoxShape>(btVector3(bt(def.half_length_u / m.units.length),
                                                        bt(def.half_length_v / m.units.length),
                                                        bt(kPanelHalfThickness)));
      box->setMargin(bt(kPanelMargin));
      shape = std::move(box);
      offset = to_bt(-kPanelHalfThickness * m.units.length * normal, m.units.length);
    }
    m.wall_rotation.emplace_back(bt(q.x()), bt(q.y()), bt(q.z()), bt(q.w()));
    m.wall_shape_offset.push_back(offset);
    m.wall_point.push_back(def.point);
    m.wall_velocity.push_back(def.velocity);
    m.wall_force.push_back(Eigen::Vector3d::Zero());
    m.wall_floating.push_back(false);
    m.wall_load.push_back(0.0);
    btRigidBody::btRigidBodyConstructionInfo construction(0, nullptr, shape.get(), btVector3(0, 0, 0));
    construction.m_startWorldTransform = m.wall_transform(w);
    construction.m_friction = 0;
    construction.m_restitution = 0;
    auto body = std::make_unique<btRigidBody>(construction);
    body->setActivationState(DISABLE_DEACTIVATION);
    body->setContactProcessingThreshold(bt(kContactProcessingThreshold));
    body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
    body->setUserPointer(impl_.get());
    body->setUserIndex(def.material);
    body->setUserIndex2(wall_tag(static_cast<int>(w)));
    m.walls.push_back(std::move(body));
    if (!def.velocity.isZero()) m.make_kinematic(w);
    m.add_wall(w);
    m.shapes.push_back(std::move(shape));
  }
  if (m.soft) m.soft_checks = m.check_soft_contacts(world);
  m.read_state();
}

BulletEngine::~BulletEngine() {
  if (!impl_) return;
  for (auto& body : impl_->bodies) impl_->world->removeRigidBody(body.get());
  for (auto& wall : impl_->walls) impl_->world->removeRigidBody(wall.get());
}

double BulletEngine::time_step() const { return impl_->time_step_si; }
std::int64_t BulletEngine::steps_taken() const { return impl_->steps; }
std::int64_t BulletEngine::sphere_count() const { return impl_->sphere_total; }
const std::vector<SoftContactCheck>& BulletEngine::soft_contact_checks() const { return impl_->soft_checks; }
double BulletEngine::length_unit() const { return impl_->units.length; }
double BulletEngine::time_unit() const { return impl_->units.time; }
double BulletEngine::mass_unit() const { return impl_->units.mass; }

protocol::StepFaults BulletEngine::step(std::int64_t count, protocol::StepHook* hook) {
  Impl& m = *impl_;
  for (std::int64_t i = 0; i < count; ++i) {
    // 1. walls: the pose after this step; Bullet takes the kinematic velocity from the two poses.
    for (std::size_t w = 0; w < m.walls.size(); ++w) {
      if (m.wall_floating[w]) {  // moved by Bullet: only its load
        m.walls[w]->applyCentralForce(btVector3(0, 0, bt(-m.wall_load[w] / m.units.force())));
        continue;
      }
      if (m.wall_velocity[w].isZero()) {
        if (m.walls[w]->isKinematicObject()) m.walls[w]->setWorldTransform(m.wall_transform(w));
        continue;
      }
      m.wall_point[w] += m.time_step_si * m.wall_velocity[w];
      m.walls[w]->setWorldTransform(m.wall_transform(w));
    }
    // 2. external forces (cleared by Bullet after every step).
    for (std::size_t b = 0; b < m.bodies.size(); ++b)
      if (!m.external_force[b].isZero()) m.bodies[b]->applyCentralForce(to_bt(m.external_force[b], m.units.force()));
    // 3. exactly one internal step of dt (the default fixed step of 1/60 would skip steps).
    m.world->stepSimulation(bt(m.time_step), 1, bt(m.time_step));
    ++m.steps;
    // 4. read back.
    m.read_state();
    m.read_contacts();
    protocol::StepFaults faults = m.faults();
    if (faults.any()) return faults;
    // 5. the protocol's hook: what it sets acts from the next step.
    if (hook && !hook->after_step(*this)) break;
  }
  return {};
}

protocol::BodyStateView BulletEngine::bodies() const {
  return {impl_->position, impl_->orientation, impl_->velocity, impl_->angular_velocity};
}

Eigen::Vector3d BulletEngine::wall_force(int wall) const { return impl_->wall_force[static_cast<std::size_t>(wall)]; }
Eigen::Vector3d BulletEngine::wall_point(int wall) const { return impl_->wall_point[static_cast<std::size_t>(wall)]; }

protocol::EngineCapabilities BulletEngine::capabilities() const {
  return {.exact_resume = false, .elastic_energy = false, .floating_walls = !impl_->soft};
}

void BulletEngine::float_wall(int wall, double mass, double downward_force) {
  Impl& m = *impl_;
  const auto w = static_cast<std::size_t>(wall);
  if (!m.wall_floating[w]) m.make_floating(w, mass / m.units.mass);
  m.wall_load[w] = downward_force;
}

double BulletEngine::wall_velocity_z(int wall) const { return impl_->wall_velocity[static_cast<std::size_t>(wall)].z(); }

void BulletEngine::set_wall_velocity(int wall, const Eigen::Vector3d& velocity) {
  const auto w = static_cast<std::size_t>(wall);
  if (impl_->wall_floating[w]) impl_->end_floating(w);
  impl_->wall_velocity[w] = velocity;
  if (!velocity.isZero()) impl_->make_kinematic(w);
}

void BulletEngine::move_wall(int wall, const Eigen::Vector3d& point) {
  Impl& m = *impl_;
  const auto w = static_cast<std::size_t>(wall);
  m.wall_point[w] = point;
  // A teleport: both poses, so the kinematic velocity of the next step does not see the jump.
  const btTransform t = m.wall_transform(w);
  m.walls[w]->setWorldTransform(t);
  m.walls[w]->setInterpolationWorldTransform(t);
  m.world->updateSingleAabb(m.walls[w].get());
}

void BulletEngine::set_size_scale(double factor) {
  Impl& m = *impl_;
  m.size_scale = factor;
  for (std::size_t b = 0; b < m.bodies.size(); ++b) {
    auto& children = m.spheres[b];
    for (std::size_t s = 0; s < children.size(); ++s) children[s]->setUnscaledRadius(bt(m.defined_radius[b][s] * factor));
    if (btCompoundShape* compound = m.compounds[b]) {
      for (std::size_t s = 0; s < children.size(); ++s)
        compound->updateChildTransform(static_cast<int>(s),
                                       btTransform(btQuaternion::getIdentity(), m.defined_offset[b][s] * bt(factor)),
                                       false);
      compound->recalculateLocalAabb();
    }
    // Masses and inertias keep their full-size values (engine.h).
    m.world->updateSingleAabb(m.bodies[b].get());
  }
}

void BulletEngine::set_external_force(int body, const Eigen::Vector3d& force) {
  impl_->external_force[static_cast<std::size_t>(body)] = force;
}

namespace {

constexpr std::int64_t kStateVersion = 1;  // of the "bullet" state

// The state's fields once, for saving and restoring (core/state_fields.h).
template <class Step, class Real, class Vectors, class Quaternions, class Visit>
void visit_state(Step& steps, Real& size_scale, Vectors& position, Quaternions& orientation, Vectors& velocity,
                 Vectors& angular_velocity, Vectors& wall_point, Vectors& wall_velocity, Visit&& visit) {
  visit("steps", steps);
  visit("size_scale", size_scale);
  visit("position", position);
  visit("orientation", orientation);
  visit("velocity", velocity);
  visit("angular_velocity", angular_velocity);  // rad/s, space frame
  visit("wall_point", wall_point);
  visit("wall_velocity", wall_velocity);
}

}  // namespace

scene::EngineState BulletEngine::save_state() const {
  const Impl& m = *impl_;
  scene::EngineState state;
  visit_state(m.steps, m.size_scale, m.position, m.orientation, m.velocity, m.angular_velocity, m.wall_point,
              m.wall_velocity, core::StateWriter(state, backend_name(), kStateVersion));
  return state;
}

void BulletEngine::restore_state(const scene::EngineState& state) {
  Impl& m = *impl_;
  std::int64_t steps = 0;
  double size_scale = 1.0;
  std::vector<Eigen::Vector3d> position = m.position, velocity = m.velocity, angular_velocity = m.angular_velocity;
  std::vector<Eigen::Quaterniond> orientation = m.orientation;
  std::vector<Eigen::Vector3d> wall_point = m.wall_point, wall_velocity = m.wall_velocity;
  core::StateReader reader(state, backend_name(), kStateVersion);
  visit_state(steps, size_scale, position, orientation, velocity, angular_velocity, wall_point, wall_velocity, reader);
  reader.finish();
  m.steps = steps;
  set_size_scale(size_scale);
  for (std::size_t w = 0; w < m.walls.size(); ++w) {
    move_wall(static_cast<int>(w), wall_point[w]);
    set_wall_velocity(static_cast<int>(w), wall_velocity[w]);
  }
  for (std::size_t b = 0; b < m.bodies.size(); ++b) {
    const Eigen::Quaterniond& q = orientation[b];
    const btTransform t(btQuaternion(bt(q.x()), bt(q.y()), bt(q.z()), bt(q.w())), to_bt(position[b], m.units.length));
    btRigidBody& body = *m.bodies[b];
    body.setCenterOfMassTransform(t);
    body.setInterpolationWorldTransform(t);
    body.setLinearVelocity(to_bt(velocity[b], m.units.velocity()));
    body.setAngularVelocity(to_bt(angular_velocity[b], m.units.angular_velocity()));
    body.setInterpolationLinearVelocity(body.getLinearVelocity());
    body.setInterpolationAngularVelocity(body.getAngularVelocity());
    m.world->updateSingleAabb(&body);
  }
  m.read_state();
}

protocol::ContactStatistics BulletEngine::contact_statistics() const { return impl_->statistics; }

std::int64_t BulletEngine::manifold_count() const { return impl_->dispatcher->getNumManifolds(); }

void BulletEngine::collect_overlap_ratios(std::vector<double>& ratios) const {
  ratios.insert(ratios.end(), impl_->overlap_ratios.begin(), impl_->overlap_ratios.end());
}

void BulletEngine::collect_contacts(std::vector<protocol::ContactView>& contacts) const {
  const Impl& m = *impl_;
  const double to_force = m.units.impulse() / m.time_step_si;
  for (int i = 0; i < m.dispatcher->getNumManifolds(); ++i) {
    const btPersistentManifold* manifold = m.dispatcher->getManifoldByIndexInternal(i);
    const int tag0 = manifold->getBody0()->getUserIndex2();
    const int tag1 = manifold->getBody1()->getUserIndex2();
    if (tag0 < 0 && tag1 < 0) continue;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& cp = manifold->getContactPoint(p);
      if (!solved(cp)) continue;
      const double force = static_cast<double>(cp.getAppliedImpulse()) * to_force;
      if (tag0 >= 0 && tag1 >= 0) {
        contacts.push_back({from_bt(m.sphere_centre(tag0, cp.m_index0), m.units.length),
                            from_bt(m.sphere_centre(tag1, cp.m_index1), m.units.length), force, tag0, tag1});
      } else if (tag0 >= 0) {
        contacts.push_back({from_bt(m.sphere_centre(tag0, cp.m_index0), m.units.length),
                            from_bt(cp.getPositionWorldOnB(), m.units.length), force, tag0, protocol::kWallBody});
      } else {
        contacts.push_back({from_bt(m.sphere_centre(tag1, cp.m_index1), m.units.length),
                            from_bt(cp.getPositionWorldOnA(), m.units.length), force, tag1, protocol::kWallBody});
      }
    }
  }
}

void BulletEngine::collect_spheres(std::vector<protocol::SphereView>& spheres) const {
  const Impl& m = *impl_;
  for (std::size_t b = 0; b < m.bodies.size(); ++b)
    for (std::size_t c = 0; c < m.spheres[b].size(); ++c)
      spheres.push_back({from_bt(m.sphere_centre(static_cast<int>(b), static_cast<int>(c)), m.units.length),
                         static_cast<double>(m.spheres[b][c]->getRadius()) * m.units.length, static_cast<int>(b)});
}

}  // namespace shearbox::bullet
