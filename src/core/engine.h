// The engine interface: what the protocol needs of any backend (the DEM engine of src/dem, the
// Bullet adapter). It is small on purpose: build a world, step it, move walls, push bodies, and
// read a state view and wall forces. The protocol never knows which engine it drives.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene/engine_state.h"

namespace shearbox::protocol {

struct MaterialDefinition {
  std::string name;
  bool rigid = false;
  double density = 0.0;         // kg/m^3
  double youngs_modulus = 0.0;  // Pa
  double poisson_ratio = 0.0;
};

struct InteractionDefinition {
  int material_a = 0;  // index into WorldDefinition::materials
  int material_b = 0;
  double friction = 0.0;
  double restitution = 1.0;
};

// The spheres of a body at scale 1, in its principal (body) frame about its centre of mass, and
// how the scene names it. The bodies of a clump template share one shape (the template at D = 1)
// and differ by their scale, so a world of N bodies holds its templates once, not N copies.
struct ShapeDefinition {
  std::vector<Eigen::Vector3d> sphere_offsets;  // body frame, from the centre of mass, at scale 1
  std::vector<double> sphere_radii;             // at scale 1
  // The clump template ("sphere" for a single sphere; empty for a body given sphere by sphere),
  // the template frame in the body frame (q_space_from_template = q_body * body_from_template),
  // and the centre of mass seen from the template origin (template frame, at scale 1).
  std::string template_name;
  Eigen::Quaterniond body_from_template = Eigen::Quaterniond::Identity();
  Eigen::Vector3d centre_of_mass_in_template = Eigen::Vector3d::Zero();
};

// A rigid body: a sphere, or a clump of spheres given in its principal (body) frame about its
// centre of mass, with the mass properties computed by src/clump.
struct BodyDefinition {
  std::shared_ptr<const ShapeDefinition> shape;  // shared with the other bodies of its template
  double scale = 1.0;  // the shape's lengths times this are the body's, m (a template's body: its D)
  int material = 0;
  double mass = 0.0;                                            // kg
  Eigen::Vector3d principal_moments = Eigen::Vector3d::Zero();  // kg m^2
  Eigen::Vector3d position = Eigen::Vector3d::Zero();           // m, centre of mass
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body (principal) -> space
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          // m/s
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // rad/s, space frame

  std::size_t sphere_count() const { return shape->sphere_radii.size(); }
  // Sphere s, m: the shape's times the scale, the one product every engine and writer takes (so
  // they agree to the bit; a body of its own spheres has scale 1, which leaves them exact).
  Eigen::Vector3d sphere_offset(std::size_t s) const { return shape->sphere_offsets[s] * scale; }
  double sphere_radius(std::size_t s) const { return shape->sphere_radii[s] * scale; }
  double smallest_sphere_radius() const {
    double smallest = sphere_radius(0);
    for (std::size_t s = 1; s < sphere_count(); ++s) smallest = std::min(smallest, sphere_radius(s));
    return smallest;
  }
  // Gives the body spheres of its own (m, body frame), at scale 1: a body given sphere by sphere.
  void set_spheres(std::vector<Eigen::Vector3d> offsets, std::vector<double> radii) {
    auto own = std::make_shared<ShapeDefinition>();
    own->sphere_offsets = std::move(offsets);
    own->sphere_radii = std::move(radii);
    shape = std::move(own);
    scale = 1.0;
  }
};

enum class WallShape {
  plane,  // infinite, one-sided: particles on the side the normal points to
  panel   // finite rectangle centred on `point`, spanned by axis_u and normal x axis_u
};

struct WallDefinition {
  std::string name;
  WallShape shape = WallShape::plane;
  int material = 0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   // m
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ(); // unit
  Eigen::Vector3d axis_u = Eigen::Vector3d::UnitX(); // panel only: unit, normal to `normal`
  double half_length_u = 0.0;                        // m, panel only
  double half_length_v = 0.0;                        // m, panel only
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // m/s, prescribed translation
};

struct WorldDefinition {
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);  // m/s^2
  std::vector<MaterialDefinition> materials;
  std::vector<InteractionDefinition> interactions;
  std::vector<BodyDefinition> bodies;
  std::vector<WallDefinition> walls;
};

// What every engine needs of a world's bodies before it builds them: spheres (as many offsets as
// radii, at least one), a positive scale and a positive mass. Throws std::invalid_argument
// naming the first body that has not.
inline void check_bodies(const WorldDefinition& world) {
  for (std::size_t b = 0; b < world.bodies.size(); ++b) {
    const BodyDefinition& body = world.bodies[b];
    const std::string name = "body " + std::to_string(b) + ": ";
    if (!body.shape || body.shape->sphere_radii.empty() ||
        body.shape->sphere_offsets.size() != body.shape->sphere_radii.size())
      throw std::invalid_argument(name + "needs as many sphere offsets as radii (at least one)");
    if (!(body.scale > 0.0)) throw std::invalid_argument(name + "its scale must be > 0");
    if (!(body.mass > 0.0)) throw std::invalid_argument(name + "mass must be > 0");
  }
}

// Read-only view of the bodies' state, valid until the next step.
struct BodyStateView {
  std::span<const Eigen::Vector3d> position;          // m, centre of mass
  std::span<const Eigen::Quaterniond> orientation;    // body (principal) -> space
  std::span<const Eigen::Vector3d> velocity;          // m/s
  std::span<const Eigen::Vector3d> angular_velocity;  // rad/s, space frame
};

struct ContactStatistics {
  std::int64_t contact_count = 0;    // sphere-sphere and sphere-wall contacts in force
  std::int64_t particle_contact_count = 0;  // sphere-sphere contacts in force
  double max_overlap_ratio = 0.0;    // largest overlap / smaller radius, this step
};

// One sphere as the engine has it now (for pictures).
struct SphereView {
  Eigen::Vector3d centre;  // m
  double radius;           // m, at the current size scale
  int body;
};

// One contact in force now (for force chains): between two spheres, or a sphere and a wall.
struct ContactView {
  Eigen::Vector3d from;  // m, centre of the first sphere
  Eigen::Vector3d to;    // m, centre of the second sphere, or the contact point on the wall
  double normal_force;   // N
  int body_a;            // the first sphere's body
  int body_b;            // the second sphere's body, or kWallBody
};
inline constexpr int kWallBody = -1;

// What an engine can do beyond the minimum, declared rather than signalled by zeros: the
// methods these guard throw std::logic_error on an engine that cannot.
struct EngineCapabilities {
  // restore_state() continues bit for bit, as if never stopped (else a restored run is
  // another realisation of the same scene: Bullet's contact cache is not part of its state).
  bool exact_resume = false;
  // elastic_energy() is the energy stored in the contacts (else it is not known: rigid or
  // solver-internal contacts).
  bool elastic_energy = false;
  // float_wall / wall_velocity_z: the engine integrates a wall as a body itself (else the
  // protocol's law moves it by its velocity).
  bool floating_walls = false;
};

// Figures an engine reports about itself (0 where they do not apply).
struct EngineInfo {
  int threads = 1;
  double time_step_limit = 0.0;     // s, the stability limit the time step was checked against
  double rayleigh_time_step = 0.0;  // s
  std::int64_t neighbour_rebuilds = 0;
  int scalar_bytes = 8;  // sizeof the engine's floating-point type (4: shearbox-float32's Bullet)
};

// A step's faults, returned as data (MuJoCo's warnings, Jolt's EPhysicsUpdateError): the engine
// stops after the step that found one and returns them, and never throws from its step loop;
// the protocol turns them into an error (throw_if_faulted).
struct StepFaults {
  bool non_finite = false;            // NaN or infinity in a body's velocity or spin
  bool runaway = false;               // a body moved more than its smallest radius in one step
  bool overlap_beyond_bound = false;  // a contact overlaps by its smaller radius or more
  std::int64_t step = 0;              // the step that found them (0-based)
  std::int64_t body = -1;             // the first body at fault (-1: none)
  std::string message;                // names the step and the body or the contact
  bool any() const { return non_finite || runaway || overlap_beyond_bound; }
};

// NaN, runaway velocity or overlap beyond a bound. The message names the step and the body.
class NumericalFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws NumericalFailure with the faults' message when there are any (exit 3 in the command).
inline void throw_if_faulted(const StepFaults& faults) {
  if (faults.any()) throw NumericalFailure(faults.message);
}

class Engine;

// Called after every step of Engine::step, on one thread, with the step's forces in place. It
// may read the engine and set wall velocities, wall points and the size scale (they act from the
// next step), but not step. Returning false ends the call to step early. What it throws ends the
// call too and comes out of Engine::step unchanged, after the engine's threads have stopped.
class StepHook {
 public:
  virtual ~StepHook() = default;
  virtual bool after_step(Engine& engine) = 0;
};

class Engine {
 public:
  virtual ~Engine() = default;

  virtual std::string backend_name() const = 0;
  virtual double time_step() const = 0;  // s
  virtual std::int64_t steps_taken() const = 0;
  double time() const { return static_cast<double>(steps_taken()) * time_step(); }  // s, simulated
  virtual EngineInfo info() const = 0;
  virtual EngineCapabilities capabilities() const = 0;

  // Advances `count` steps, fewer if the hook says stop or a step faults: then the faults of that
  // step are returned (none otherwise). What the hook throws comes out unchanged.
  [[nodiscard]] virtual StepFaults step(std::int64_t count, StepHook* hook = nullptr) = 0;

  virtual BodyStateView bodies() const = 0;
  virtual std::int64_t sphere_count() const = 0;

  // Force exerted by the particles on a wall during the last step, N.
  virtual Eigen::Vector3d wall_force(int wall) const = 0;
  virtual Eigen::Vector3d wall_point(int wall) const = 0;
  virtual void set_wall_velocity(int wall, const Eigen::Vector3d& velocity) = 0;
  // Puts a wall's point elsewhere at once (the plate lowered onto the packing), m.
  virtual void move_wall(int wall, const Eigen::Vector3d& point) = 0;

  // Multiplies every sphere radius and offset by `factor` relative to the definition (the growth
  // stage). Masses and inertias keep their full-size values, so the stable time step does not
  // shrink while the particles are small. The scale is part of the engine's state, not of its
  // model.
  virtual void set_size_scale(double factor) = 0;

  // The engine's complete state as one versioned blob (scene/engine_state.h: MuJoCo's
  // mj_getState, Jolt's SaveState): bodies, walls (points and velocities), the size scale,
  // contact history, the step count and whatever else the next step reads. restore_state on an
  // engine built from the same world continues as the saved one would have: bit for bit where
  // capabilities().exact_resume. Throws std::invalid_argument for a blob of another engine or
  // format version, or of another world (a field of another length).
  virtual scene::EngineState save_state() const = 0;
  virtual void restore_state(const scene::EngineState& state) = 0;

  // Only where capabilities().floating_walls: the engine integrates a wall itself as a body free
  // to translate along z only, of `mass` (kg), under gravity, its contacts and `downward_force`
  // (N) -- the plate's law of top_plate.h solved inside the engine's contact solve, which rigid
  // contacts need. Called after every step while the wall is free, with the force for the next
  // step; the wall's velocity then evolves in the engine (wall_velocity_z), and
  // set_wall_velocity returns it to prescribed motion.
  virtual void float_wall(int /*wall*/, double /*mass*/, double /*downward_force*/) { cannot("float a wall"); }
  virtual double wall_velocity_z(int /*wall*/) const { cannot("float a wall"); }  // m/s, of a floating wall

  virtual ContactStatistics contact_statistics() const = 0;
  // Overlap / smaller radius of every contact in force now (for percentiles), appended.
  virtual void collect_overlap_ratios(std::vector<double>& ratios) const = 0;
  // Elastic energy stored in the contacts now, J; only where capabilities().elastic_energy.
  virtual double elastic_energy() const { cannot("tell the contacts' elastic energy"); }
  // Every sphere, and every contact in force, now; appended.
  virtual void collect_spheres(std::vector<SphereView>& spheres) const = 0;
  virtual void collect_contacts(std::vector<ContactView>& contacts) const = 0;

 private:
  // A capability asked of an engine that declares it does not have it: a bug in the caller.
  [[noreturn]] void cannot(const char* what) const {
    throw std::logic_error("the " + backend_name() + " engine cannot " + what + " (EngineCapabilities)");
  }
};

}  // namespace shearbox::protocol
