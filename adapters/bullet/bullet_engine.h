// The Bullet backend behind the protocol's Engine interface (docs/bullet.md).
//
// Bullet (btDiscreteDynamicsWorld, btSequentialImpulseConstraintSolver, double precision) runs
// the same WorldDefinition as the DEM engine, in the scaled units of bullet_units.h. One step:
//   1. walls      every moving wall's pose advances by dt x (the velocity the protocol set); the
//                 wall is a kinematic body, so Bullet derives its velocity from the two poses
//   2. forces     external forces (applyCentralForce)
//   3. bullet     stepSimulation(dt, 1, dt): exactly one internal step of dt
//   4. read back  poses and velocities (SI), wall forces from the manifolds' impulses, contact
//                 statistics; NaN and runaway bodies throw NumericalFailure
//   5. hook       the protocol's StepHook (plate law, measurements); false ends the call
// This header includes no Bullet header (pimpl): only adapters/bullet/*.cpp see Bullet.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/engine.h"
#include "scene/scene_spec.h"

namespace shearbox::bullet {

// Sizes of Bullet's own types as the library was built and as this adapter was compiled; a
// mismatch of BT_USE_DOUBLE_PRECISION between the two breaks the ABI silently.
struct BulletAbiCheck {
  std::size_t adapter_scalar_size = 0;  // sizeof(btScalar) here
  double inverse_mass_of_mass_2 = 0.0;  // btRigidBody(mass 2).getInvMass(), from the library
  double gravity_z_read_back = 0.0;     // a world's gravity (0, 0, -9.81) read back, from the library
};
BulletAbiCheck bullet_abi_check();
// sizeof(btScalar) the adapter was compiled with: 8 (bullet-float64), 4 (shearbox-float32).
std::size_t bullet_scalar_size();

// An interaction whose soft contacts cannot give the requested restitution at the scene's step
// (soft_contact.h): the stiffest contact of the pair, its omega h, what it gives, and the step
// that would give the request within kSoftRestitutionTolerance.
struct SoftContactCheck {
  std::string material_a, material_b;
  double requested_restitution = 0.0;
  double given_restitution = 0.0;  // soft_contact_restitution at omega h: the mean over the phase of first touch
  double given_lowest = 0.0, given_highest = 0.0;  // its range over that phase
  double omega_step = 0.0;         // sqrt(k / m*) dt of the stiffest contact (lightest m*)
  double largest_time_step = 0.0;  // s; 0 when no step does (e = 1: (1) always dissipates)
};
inline constexpr double kSoftRestitutionTolerance = 0.03;  // relative
// "warning: /numerics/bullet/time_step: ..." naming the pair, the restitution given and the step needed.
std::string soft_contact_warning(const SoftContactCheck& check, double time_step);

class BulletEngine final : public protocol::Engine {
 public:
  // Throws std::invalid_argument (naming /numerics/bullet/...) for unusable settings.
  BulletEngine(const protocol::WorldDefinition& world, const scene::BulletNumerics& numerics);
  ~BulletEngine() override;
  BulletEngine(const BulletEngine&) = delete;
  BulletEngine& operator=(const BulletEngine&) = delete;

  std::string backend_name() const override { return "bullet"; }
  double time_step() const override;
  std::int64_t steps_taken() const override;
  // One thread (Debian's Bullet is not multithreaded); rigid contacts have no stability limit.
  protocol::EngineInfo info() const override { return {1, 0.0, 0.0, 0, static_cast<int>(bullet_scalar_size())}; }

  protocol::StepFaults step(std::int64_t count, protocol::StepHook* hook = nullptr) override;

  protocol::BodyStateView bodies() const override;
  std::int64_t sphere_count() const override;

  Eigen::Vector3d wall_force(int wall) const override;
  Eigen::Vector3d wall_point(int wall) const override;
  void set_wall_velocity(int wall, const Eigen::Vector3d& velocity) override;
  void move_wall(int wall, const Eigen::Vector3d& point) override;
  void set_size_scale(double factor) override;
  void set_external_force(int body, const Eigen::Vector3d& force);
  // Rigid contacts: the wall becomes a dynamic Bullet body (vertical translation only, the force
  // applied each step), so that the plate's law is solved with the contacts. Soft contacts
  // return false: the protocol's explicit law on the implicit spring is stable (docs/bullet.md).
  void float_wall(int wall, double mass, double downward_force) override;
  double wall_velocity_z(int wall) const override;

  // The "bullet" state: the step count, the size scale, the bodies and the walls (no contact
  // cache: a restore is another realisation, capabilities().exact_resume is false).
  scene::EngineState save_state() const override;
  void restore_state(const scene::EngineState& state) override;

  protocol::ContactStatistics contact_statistics() const override;
  void collect_overlap_ratios(std::vector<double>& ratios) const override;
  // Rigid (or Bullet-internal soft) contacts: no elastic energy is known, nor an exact resume
  // (the contact cache and warm-start impulses are not part of the state).
  // Rigid contacts float the plate in Bullet's solve (float_wall); soft ones leave it to the protocol.
  protocol::EngineCapabilities capabilities() const override;
  void collect_spheres(std::vector<protocol::SphereView>& spheres) const override;
  // The touching manifold points of the last step, with their normal impulse / dt.
  void collect_contacts(std::vector<protocol::ContactView>& contacts) const override;

  // Bullet's persistent manifolds now (docs/bullet.md "Cost": one per close sphere pair).
  std::int64_t manifold_count() const;

  // Soft contacts: the interactions whose restitution is off by more than the tolerance at this
  // step (empty for rigid contacts), computed when the engine is built.
  const std::vector<SoftContactCheck>& soft_contact_checks() const;

  // The scaled units Bullet runs in (bullet_units.h): D, sqrt(D/g), rho D^3.
  double length_unit() const;  // m
  double time_unit() const;    // s
  double mass_unit() const;    // kg

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace shearbox::bullet
