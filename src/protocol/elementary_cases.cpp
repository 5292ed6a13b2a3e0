#include "protocol/elementary_cases.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "clump/clump_template.h"

namespace shearbox::protocol {
namespace {

constexpr double kGravity = 9.81;  // m/s^2
// The flat clump's centre of mass is D/4 above the plane and D/4 inside its outer feet (their
// centres): it tips over rather than slides once tan theta > 1, whatever the friction.
constexpr double kTippingTangent = 1.0;
// The column is settled when its kinetic energy is below this fraction of W r (W its weight, r the radius).
constexpr double kQuietFraction = 1e-6;

// ---- worlds ----

// Grain material 0 and a rigid wall material 1; interactions grain-grain and grain-wall.
WorldDefinition base_world(const ElementaryParameters& p, double friction, double restitution) {
  WorldDefinition world;
  MaterialDefinition grain;
  grain.name = "grain";
  grain.density = p.density;
  grain.youngs_modulus = p.youngs_modulus * p.alpha;
  grain.poisson_ratio = p.poisson_ratio;
  MaterialDefinition wall;
  wall.name = "wall";
  wall.rigid = true;
  world.materials = {grain, wall};
  world.interactions = {{0, 0, friction, restitution}, {0, 1, friction, restitution}};
  return world;
}

BodyDefinition sphere_body(double radius, double density, const Eigen::Vector3d& position) {
  BodyDefinition body;
  body.set_spheres({Eigen::Vector3d::Zero()}, {radius});
  body.mass = 4.0 / 3.0 * std::numbers::pi * radius * radius * radius * density;
  body.principal_moments = Eigen::Vector3d::Constant(0.4 * body.mass * radius * radius);
  body.position = position;
  return body;
}

// Four spheres of diameter D/2 in a flat square of side D/2 (template x-y plane), resting on
// their four feet on z = 0: it cannot roll, so it only sticks or slides.
BodyDefinition flat_square_clump(double diameter, double density) {
  scene::ClumpTemplate square;
  square.name = "square";
  const double a = 0.25;
  for (const auto& [x, y] : {std::pair{-a, -a}, {a, -a}, {a, a}, {-a, a}}) square.spheres.push_back({{x, y, 0.0}, 0.5});
  const clump::ClumpShape shape =
      clump::make_clump_shape(square, diameter, density, scene::MassPropertiesMethod::voxel, 0.5 * diameter / 20.0);
  BodyDefinition body;
  body.set_spheres(shape.body_offsets, shape.radii);
  body.mass = shape.mass_properties.mass;
  body.principal_moments = shape.mass_properties.principal_moments;
  body.position = shape.mass_properties.centre_of_mass + Eigen::Vector3d(0.0, 0.0, 0.25 * diameter);
  body.orientation = shape.template_from_body;
  return body;
}

WallDefinition plane(const Eigen::Vector3d& point, const Eigen::Vector3d& normal, std::string name) {
  WallDefinition wall;
  wall.name = std::move(name);
  wall.material = 1;
  wall.point = point;
  wall.normal = normal.normalized();
  wall.axis_u = wall.normal.unitOrthogonal();
  return wall;
}

// Hertz's impact duration of a sphere on a rigid plane (Johnson ch. 11), s: the scale of the
// simulated time a bounce needs.
double hertz_duration(double radius, double mass, double effective_modulus, double speed) {
  const double peak = std::pow(15.0 * mass * speed * speed / (16.0 * effective_modulus * std::sqrt(radius)), 0.4);
  return 2.9432 * peak / speed;
}

// ---- the cases ----

// A sphere starting 2 % of its radius above a rigid floor, moving at `velocity`, no gravity; it
// runs until it has touched and left the floor, at most 100 Hertz durations.
ElementaryCase bounce_case(ElementaryKind kind, const ElementaryParameters& p, double friction, double restitution,
                           const Eigen::Vector3d& velocity) {
  ElementaryCase c;
  c.kind = kind;
  const double radius = 0.5 * p.diameter * p.alpha;
  c.world = base_world(p, friction, restitution);
  c.world.gravity = Eigen::Vector3d::Zero();
  BodyDefinition ball = sphere_body(radius, p.density, {0.0, 0.0, 1.02 * radius});
  ball.velocity = velocity;
  c.world.bodies = {ball};
  c.world.walls = {plane(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), "floor")};
  const double modulus = p.youngs_modulus * p.alpha / (1.0 - p.poisson_ratio * p.poisson_ratio);
  const double speed = -velocity.z();
  c.duration = 0.02 * radius / speed + 100.0 * hertz_duration(radius, ball.mass, modulus, speed);
  return c;
}

ElementaryCase drop_case(const ElementaryParameters& p, double e) {
  const double speed = 0.5 * std::sqrt(p.alpha);
  ElementaryCase c = bounce_case(ElementaryKind::drop, p, 0.0, e, {0.0, 0.0, -speed});
  ElementaryResult r;
  r.name = fmt::format("drop e={:g}", e);
  r.quantity = "restitution (rebound / approach speed)";
  r.expected = e;
  r.reference = e;
  c.rows = {r};
  return c;
}

ElementaryCase oblique_case(const ElementaryParameters& p) {
  const double mu = p.impact_friction, e = p.impact_restitution;
  const double normal_speed = 0.5 * std::sqrt(p.alpha), tangential_speed = 2.0 * std::sqrt(p.alpha);
  const double radius = 0.5 * p.diameter * p.alpha;
  const bool sliding = tangential_speed > 3.5 * mu * (1.0 + e) * normal_speed;
  const double change = sliding ? mu * (1.0 + e) * normal_speed : 2.0 / 7.0 * tangential_speed;
  const double spin = sliding ? 2.5 * change / radius : (tangential_speed - change) / radius;
  const std::string regime = sliding ? "gross sliding" : "leaves rolling";
  ElementaryResult speed_change, spin_result;
  speed_change.name = fmt::format("oblique mu={:g} e={:g} ({})", mu, e, regime);
  speed_change.quantity = "loss of tangential speed (m/s)";
  speed_change.expected = change;
  spin_result.name = speed_change.name;
  spin_result.quantity = "spin about y (rad/s)";
  spin_result.expected = spin;
  // Without friction both expected values are 0: errors are then against v_t and v_t / r.
  speed_change.reference = change > 0.0 ? change : tangential_speed;
  spin_result.reference = spin > 0.0 ? spin : tangential_speed / radius;
  if (change == 0.0) speed_change.note = spin_result.note = "error relative to v_t (resp. v_t / r): expected 0";
  ElementaryCase c = bounce_case(ElementaryKind::oblique, p, mu, e, {tangential_speed, 0.0, -normal_speed});
  c.rows = {speed_change, spin_result};
  return c;
}

// The flat clump on the floor under gravity tilted by atan(tan_theta) about y (down-slope = +x):
// settles for `settle` s, then its motion over the next `window` s.
ElementaryCase incline_case(ElementaryKind kind, const ElementaryParameters& p, double tan_theta, double settle,
                            double window) {
  ElementaryCase c;
  c.kind = kind;
  const double theta = std::atan(tan_theta);
  c.world = base_world(p, p.incline_friction, 0.5);
  c.world.gravity = kGravity * Eigen::Vector3d(std::sin(theta), 0.0, -std::cos(theta));
  c.world.bodies = {flat_square_clump(2.0 * p.diameter * p.alpha, p.density)};
  c.world.walls = {plane(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), "floor")};
  c.settle = settle;
  c.duration = window;
  return c;
}

std::vector<ElementaryCase> incline_cases(const ElementaryParameters& p) {
  const double mu = p.incline_friction;
  const double time_scale = std::sqrt(p.alpha);
  const double foot_radius = 0.5 * p.diameter * p.alpha;
  std::vector<ElementaryCase> cases;
  if (mu > 0.0) {
    ElementaryResult stick;
    stick.name = fmt::format("incline mu={:g} tan={:g} (sticks)", mu, 0.8 * mu);
    stick.quantity = "slide along the slope in 0.3 s after settling (m)";
    stick.expected = 0.0;
    stick.reference = foot_radius;
    stick.note = "error relative to the foot radius";
    if (0.8 * mu > kTippingTangent) stick.note += "; tan theta > 1: the clump tips over, the closed form does not apply";
    cases.push_back(
        incline_case(ElementaryKind::incline_stick, p, 0.8 * mu, 0.2 * time_scale, 0.3 * time_scale));
    cases.back().rows = {stick};
  }
  const double tan_theta = mu > 0.0 ? 1.5 * mu : 0.5;
  const double theta = std::atan(tan_theta);
  ElementaryResult slide;
  slide.name = fmt::format("incline mu={:g} tan={:g} (slides)", mu, tan_theta);
  slide.quantity = "acceleration along the slope (m/s^2)";
  slide.expected = kGravity * (std::sin(theta) - mu * std::cos(theta));
  slide.reference = slide.expected;
  if (tan_theta > kTippingTangent) slide.note = "tan theta > 1: the clump tips over, the closed form does not apply";
  cases.push_back(incline_case(ElementaryKind::incline_slide, p, tan_theta, 0.05 * time_scale, 0.2 * time_scale));
  cases.back().rows = {slide};
  return cases;
}

// 36 spheres (3 x 3 x 4, jittered) dropped into a 7 r square column; settled until the kinetic
// energy is below 1e-6 W r (or 0.5 s x alpha^(1/2)); the floor's pressure against W / A.
ElementaryCase column_case(const ElementaryParameters& p) {
  ElementaryCase c;
  c.kind = ElementaryKind::column;
  ElementaryResult r;
  r.name = fmt::format("column 36 spheres mu={:g} e={:g}", p.column_friction, p.column_restitution);
  r.quantity = "floor pressure (Pa)";
  const double radius = 0.5 * p.diameter * p.alpha;
  const double width = 7.0 * radius;
  WorldDefinition& world = c.world;
  world = base_world(p, p.column_friction, p.column_restitution);
  MaterialDefinition side;
  side.name = "side";
  side.rigid = true;
  world.materials.push_back(side);
  world.interactions.push_back({0, 2, 0.0, p.column_restitution});
  world.walls = {plane({0, 0, 0}, Eigen::Vector3d::UnitZ(), "floor"), plane({0, 0, 0}, Eigen::Vector3d::UnitX(), "x-"),
                 plane({width, 0, 0}, -Eigen::Vector3d::UnitX(), "x+"), plane({0, 0, 0}, Eigen::Vector3d::UnitY(), "y-"),
                 plane({0, width, 0}, -Eigen::Vector3d::UnitY(), "y+")};
  for (int w = 1; w < 5; ++w) world.walls[w].material = 2;
  clump::Random random(7);
  for (int layer = 0; layer < 4; ++layer)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
        world.bodies.push_back(sphere_body(radius, p.density,
                                           radius * Eigen::Vector3d(1.1 + 2.3 * i + random.uniform(-0.1, 0.1),
                                                                    1.1 + 2.3 * j + random.uniform(-0.1, 0.1),
                                                                    1.2 + 2.3 * layer)));
  double weight = 0.0;
  for (const BodyDefinition& body : world.bodies) weight += body.mass * kGravity;
  c.floor_area = width * width;
  r.expected = weight / c.floor_area;
  r.reference = r.expected;
  c.rows = {r};
  c.quiet_energy = kQuietFraction * weight * radius;
  c.duration = 0.5 * std::sqrt(p.alpha);
  c.chunk = 1e-3 * std::sqrt(p.alpha);
  return c;
}

// ---- running in process ----

// Records the largest overlap ratio of every step; stops the step call when `done` says so.
class CaseHook : public StepHook {
 public:
  std::function<bool(const Engine&)> done;
  double max_overlap_ratio = 0.0;
  bool finished_early = false;

  bool after_step(Engine& engine) override {
    max_overlap_ratio = std::max(max_overlap_ratio, engine.contact_statistics().max_overlap_ratio);
    if (done && done(engine)) {
      finished_early = true;
      return false;
    }
    return true;
  }
};

double kinetic_energy(const Engine& engine, const WorldDefinition& world) {
  const BodyStateView s = engine.bodies();
  double energy = 0.0;
  for (std::size_t b = 0; b < s.position.size(); ++b) {
    const Eigen::Vector3d w = s.orientation[b].conjugate() * s.angular_velocity[b];
    energy += 0.5 * world.bodies[b].mass * s.velocity[b].squaredNorm() +
              0.5 * w.dot(world.bodies[b].principal_moments.cwiseProduct(w));
  }
  return energy;
}

// Steps the case's engine as its kind says and returns what it saw.
ElementaryObservation observe(Engine& engine, const ElementaryCase& c, CaseHook& hook) {
  ElementaryObservation seen;
  const double dt = engine.time_step();
  switch (c.kind) {
    case ElementaryKind::drop:
    case ElementaryKind::oblique: {
      bool touched = false;
      hook.done = [&touched](const Engine& e) {
        const bool in_contact = e.contact_statistics().contact_count > 0;
        touched = touched || in_contact;
        return touched && !in_contact && e.bodies().velocity[0].z() > 0.0;
      };
      throw_if_faulted(engine.step(std::max<std::int64_t>(1, std::llround(c.duration / dt)), &hook));
      seen.velocity = engine.bodies().velocity[0];
      seen.angular_velocity = engine.bodies().angular_velocity[0];
      seen.completed = hook.finished_early;
      break;
    }
    case ElementaryKind::incline_stick:
    case ElementaryKind::incline_slide: {
      throw_if_faulted(engine.step(std::llround(c.settle / dt), &hook));
      const double x1 = engine.bodies().position[0].x(), v1 = engine.bodies().velocity[0].x(), t1 = engine.time();
      throw_if_faulted(engine.step(std::llround(c.duration / dt), &hook));
      seen.drift = engine.bodies().position[0].x() - x1;
      seen.acceleration = (engine.bodies().velocity[0].x() - v1) / (engine.time() - t1);
      break;
    }
    case ElementaryKind::column: {
      const auto chunk = std::max<std::int64_t>(1, std::llround(c.chunk / dt));
      seen.kinetic_energy = kinetic_energy(engine, c.world);
      while (engine.time() < c.duration) {
        throw_if_faulted(engine.step(chunk, &hook));
        seen.kinetic_energy = kinetic_energy(engine, c.world);
        if (seen.kinetic_energy < c.quiet_energy) break;
      }
      seen.floor_force_z = engine.wall_force(0).z();
      seen.completed = seen.kinetic_energy < c.quiet_energy;
      break;
    }
  }
  return seen;
}

}  // namespace

std::vector<ElementaryCase> elementary_cases(const ElementaryParameters& parameters) {
  std::vector<ElementaryCase> cases;
  for (const double e : parameters.drop_restitutions) cases.push_back(drop_case(parameters, e));
  cases.push_back(oblique_case(parameters));
  for (ElementaryCase& c : incline_cases(parameters)) cases.push_back(std::move(c));
  cases.push_back(column_case(parameters));
  return cases;
}

void set_measured(ElementaryCase& c, const ElementaryObservation& seen) {
  std::vector<ElementaryResult>& rows = c.rows;
  switch (c.kind) {
    case ElementaryKind::drop:
      rows[0].measured = seen.velocity.z() / -c.world.bodies[0].velocity.z();
      break;
    case ElementaryKind::oblique:
      rows[0].measured = c.world.bodies[0].velocity.x() - seen.velocity.x();
      rows[1].measured = seen.angular_velocity.y();
      break;
    case ElementaryKind::incline_stick:
      rows[0].measured = seen.drift;
      break;
    case ElementaryKind::incline_slide:
      rows[0].measured = seen.acceleration;
      break;
    case ElementaryKind::column: {
      rows[0].measured = -seen.floor_force_z / c.floor_area;
      if (!seen.completed)
        rows[0].note = fmt::format("not settled: kinetic energy {:.2e} W r at the end",
                                   kQuietFraction * seen.kinetic_energy / c.quiet_energy);
      break;
    }
  }
  if (!seen.completed && (c.kind == ElementaryKind::drop || c.kind == ElementaryKind::oblique))
    for (ElementaryResult& r : rows) r.note = "did not leave the floor within 100 contact durations";
  for (ElementaryResult& r : rows) {
    if (!r.finished) continue;
    r.error = r.reference > 0.0 ? std::abs(r.measured - r.expected) / r.reference : NAN;
    if (!std::isfinite(r.measured)) {
      r.finished = false;
      r.note = "the measured value is not finite";
    }
  }
}

std::vector<ElementaryResult> run_elementary_cases(const EngineFactory& make_engine,
                                                   const ElementaryParameters& parameters) {
  std::vector<ElementaryResult> results;
  for (ElementaryCase& c : elementary_cases(parameters)) {
    const auto start = std::chrono::steady_clock::now();
    CaseHook hook;
    try {
      const std::unique_ptr<Engine> engine = make_engine(c.world);
      const ElementaryObservation seen = observe(*engine, c, hook);
      for (ElementaryResult& r : c.rows) {
        r.steps = engine->steps_taken();
        r.time_step = engine->time_step();
        r.max_overlap_ratio = hook.max_overlap_ratio;
      }
      set_measured(c, seen);
    } catch (const std::exception& error) {
      for (ElementaryResult& r : c.rows) {
        r.finished = false;
        r.note = error.what();
      }
    }
    const double wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (ElementaryResult& r : c.rows) {
      r.wall_time_s = wall_time;
      results.push_back(r);
    }
  }
  return results;
}

}  // namespace shearbox::protocol
