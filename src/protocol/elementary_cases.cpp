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
  body.sphere_offsets = {Eigen::Vector3d::Zero()};
  body.sphere_radii = {radius};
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
  body.sphere_offsets = shape.body_offsets;
  body.sphere_radii = shape.radii;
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

// ---- running ----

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

// Runs `body` (which builds and steps an engine, filling `result`), timing it and turning an
// engine failure into an unfinished result.
template <class Body>
void run_case(ElementaryResult& result, Body&& body) {
  const auto start = std::chrono::steady_clock::now();
  try {
    body();
  } catch (const std::exception& error) {
    result.finished = false;
    result.note = error.what();
  }
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (result.finished) {
    result.error = result.reference > 0.0 ? std::abs(result.measured - result.expected) / result.reference : NAN;
    if (!std::isfinite(result.measured)) {
      result.finished = false;
      result.note = "the measured value is not finite";
    }
  }
}

void finish(ElementaryResult& result, const Engine& engine, const CaseHook& hook) {
  result.steps = engine.steps_taken();
  result.time_step = engine.time_step();
  result.max_overlap_ratio = hook.max_overlap_ratio;
}

// Hertz's impact duration of a sphere on a rigid plane (Johnson ch. 11), s: the scale of the
// simulated time a bounce needs.
double hertz_duration(double radius, double mass, double effective_modulus, double speed) {
  const double peak = std::pow(15.0 * mass * speed * speed / (16.0 * effective_modulus * std::sqrt(radius)), 0.4);
  return 2.9432 * peak / speed;
}

struct Bounce {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
};

// A sphere starting 2 % of its radius above a rigid floor, moving at `velocity`, no gravity;
// stepped until it has touched and left the floor (or 100 Hertz durations have passed).
Bounce bounce_on_floor(const EngineFactory& make_engine, const ElementaryParameters& p, double friction,
                       double restitution, const Eigen::Vector3d& velocity, ElementaryResult& result) {
  const double radius = 0.5 * p.diameter * p.alpha;
  WorldDefinition world = base_world(p, friction, restitution);
  world.gravity = Eigen::Vector3d::Zero();
  BodyDefinition ball = sphere_body(radius, p.density, {0.0, 0.0, 1.02 * radius});
  ball.velocity = velocity;
  world.bodies = {ball};
  world.walls = {plane(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), "floor")};
  const double modulus = p.youngs_modulus * p.alpha / (1.0 - p.poisson_ratio * p.poisson_ratio);
  const double speed = -velocity.z();
  const double time_limit = 0.02 * radius / speed + 100.0 * hertz_duration(radius, ball.mass, modulus, speed);

  const std::unique_ptr<Engine> engine = make_engine(world);
  CaseHook hook;
  bool touched = false;
  hook.done = [&touched](const Engine& e) {
    const bool in_contact = e.contact_statistics().contact_count > 0;
    touched = touched || in_contact;
    return touched && !in_contact && e.bodies().velocity[0].z() > 0.0;
  };
  engine->step(std::max<std::int64_t>(1, std::llround(time_limit / engine->time_step())), &hook);
  finish(result, *engine, hook);
  if (!hook.finished_early) result.note = "did not leave the floor within 100 contact durations";
  return {engine->bodies().velocity[0], engine->bodies().angular_velocity[0]};
}

std::vector<ElementaryResult> drop_cases(const EngineFactory& make_engine, const ElementaryParameters& p) {
  std::vector<ElementaryResult> results;
  const double speed = 0.5 * std::sqrt(p.alpha);
  for (const double e : p.drop_restitutions) {
    ElementaryResult r;
    r.name = fmt::format("drop e={:g}", e);
    r.quantity = "restitution (rebound / approach speed)";
    r.expected = e;
    r.reference = e;
    run_case(r, [&] {
      const Bounce bounce = bounce_on_floor(make_engine, p, 0.0, e, {0.0, 0.0, -speed}, r);
      r.measured = bounce.velocity.z() / speed;
    });
    results.push_back(r);
  }
  return results;
}

std::vector<ElementaryResult> oblique_cases(const EngineFactory& make_engine, const ElementaryParameters& p) {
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
  Bounce bounce;
  run_case(speed_change, [&] {
    bounce = bounce_on_floor(make_engine, p, mu, e, {tangential_speed, 0.0, -normal_speed}, speed_change);
    speed_change.measured = tangential_speed - bounce.velocity.x();
  });
  spin_result.steps = speed_change.steps;
  spin_result.time_step = speed_change.time_step;
  spin_result.max_overlap_ratio = speed_change.max_overlap_ratio;
  spin_result.finished = speed_change.finished;
  if (!speed_change.note.empty()) spin_result.note = speed_change.note;
  spin_result.measured = bounce.angular_velocity.y();
  if (spin_result.finished) spin_result.error = std::abs(spin_result.measured - spin) / spin_result.reference;
  return {speed_change, spin_result};
}

struct InclineMotion {
  double drift = 0.0;         // m along the slope over the window
  double acceleration = 0.0;  // m/s^2 along the slope over the window
};

// The flat clump on the floor under gravity tilted by atan(tan_theta) about y (down-slope = +x):
// settles for `settle` s, then its motion over the next `window` s.
InclineMotion incline_motion(const EngineFactory& make_engine, const ElementaryParameters& p, double tan_theta,
                             double settle, double window, ElementaryResult& result) {
  const double theta = std::atan(tan_theta);
  WorldDefinition world = base_world(p, p.incline_friction, 0.5);
  world.gravity = kGravity * Eigen::Vector3d(std::sin(theta), 0.0, -std::cos(theta));
  world.bodies = {flat_square_clump(2.0 * p.diameter * p.alpha, p.density)};
  world.walls = {plane(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), "floor")};
  const std::unique_ptr<Engine> engine = make_engine(world);
  CaseHook hook;
  const double dt = engine->time_step();
  throw_if_faulted(engine->step(std::llround(settle / dt), &hook));
  const double x1 = engine->bodies().position[0].x(), v1 = engine->bodies().velocity[0].x(), t1 = engine->time();
  throw_if_faulted(engine->step(std::llround(window / dt), &hook));
  finish(result, *engine, hook);
  return {engine->bodies().position[0].x() - x1, (engine->bodies().velocity[0].x() - v1) / (engine->time() - t1)};
}

std::vector<ElementaryResult> incline_cases(const EngineFactory& make_engine, const ElementaryParameters& p) {
  const double mu = p.incline_friction;
  const double time_scale = std::sqrt(p.alpha);
  const double foot_radius = 0.5 * p.diameter * p.alpha;
  std::vector<ElementaryResult> results;
  if (mu > 0.0) {
    ElementaryResult stick;
    stick.name = fmt::format("incline mu={:g} tan={:g} (sticks)", mu, 0.8 * mu);
    stick.quantity = "slide along the slope in 0.3 s after settling (m)";
    stick.expected = 0.0;
    stick.reference = foot_radius;
    stick.note = "error relative to the foot radius";
    if (0.8 * mu > kTippingTangent) stick.note += "; tan theta > 1: the clump tips over, the closed form does not apply";
    run_case(stick, [&] {
      stick.measured = incline_motion(make_engine, p, 0.8 * mu, 0.2 * time_scale, 0.3 * time_scale, stick).drift;
    });
    results.push_back(stick);
  }
  const double tan_theta = mu > 0.0 ? 1.5 * mu : 0.5;
  const double theta = std::atan(tan_theta);
  ElementaryResult slide;
  slide.name = fmt::format("incline mu={:g} tan={:g} (slides)", mu, tan_theta);
  slide.quantity = "acceleration along the slope (m/s^2)";
  slide.expected = kGravity * (std::sin(theta) - mu * std::cos(theta));
  slide.reference = slide.expected;
  if (tan_theta > kTippingTangent) slide.note = "tan theta > 1: the clump tips over, the closed form does not apply";
  run_case(slide, [&] {
    slide.measured =
        incline_motion(make_engine, p, tan_theta, 0.05 * time_scale, 0.2 * time_scale, slide).acceleration;
  });
  results.push_back(slide);
  return results;
}

// 36 spheres (3 x 3 x 4, jittered) dropped into a 7 r square column; settled until the kinetic
// energy is below 1e-6 W r (or 0.5 s x alpha^(1/2)); the floor's pressure against W / A.
ElementaryResult column_case(const EngineFactory& make_engine, const ElementaryParameters& p) {
  ElementaryResult r;
  r.name = fmt::format("column 36 spheres mu={:g} e={:g}", p.column_friction, p.column_restitution);
  r.quantity = "floor pressure (Pa)";
  run_case(r, [&] {
    const double radius = 0.5 * p.diameter * p.alpha;
    const double width = 7.0 * radius;
    WorldDefinition world = base_world(p, p.column_friction, p.column_restitution);
    MaterialDefinition side;
    side.name = "side";
    side.rigid = true;
    world.materials.push_back(side);
    world.interactions.push_back({0, 2, 0.0, p.column_restitution});
    world.walls = {plane({0, 0, 0}, Eigen::Vector3d::UnitZ(), "floor"), plane({0, 0, 0}, Eigen::Vector3d::UnitX(), "x-"),
                   plane({width, 0, 0}, -Eigen::Vector3d::UnitX(), "x+"),
                   plane({0, 0, 0}, Eigen::Vector3d::UnitY(), "y-"),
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
    r.expected = weight / (width * width);
    r.reference = r.expected;

    const std::unique_ptr<Engine> engine = make_engine(world);
    CaseHook hook;
    const double quiet = 1e-6 * weight * radius;
    const double time_limit = 0.5 * std::sqrt(p.alpha);
    auto kinetic_energy = [&] {
      const BodyStateView s = engine->bodies();
      double energy = 0.0;
      for (std::size_t b = 0; b < s.position.size(); ++b) {
        const Eigen::Vector3d w = s.orientation[b].conjugate() * s.angular_velocity[b];
        energy += 0.5 * world.bodies[b].mass * s.velocity[b].squaredNorm() +
                  0.5 * w.dot(world.bodies[b].principal_moments.cwiseProduct(w));
      }
      return energy;
    };
    const auto chunk = std::max<std::int64_t>(1, std::llround(1e-3 * std::sqrt(p.alpha) / engine->time_step()));
    double energy = kinetic_energy();
    while (engine->time() < time_limit) {
      throw_if_faulted(engine->step(chunk, &hook));
      energy = kinetic_energy();
      if (energy < quiet) break;
    }
    finish(r, *engine, hook);
    r.measured = -engine->wall_force(0).z() / (width * width);
    if (energy >= quiet) r.note = fmt::format("not settled: kinetic energy {:.2e} W r at the end", energy / (weight * radius));
  });
  return r;
}

}  // namespace

std::vector<ElementaryResult> run_elementary_cases(const EngineFactory& make_engine,
                                                   const ElementaryParameters& parameters) {
  std::vector<ElementaryResult> results = drop_cases(make_engine, parameters);
  for (auto&& cases : {oblique_cases(make_engine, parameters), incline_cases(make_engine, parameters)})
    results.insert(results.end(), cases.begin(), cases.end());
  results.push_back(column_case(make_engine, parameters));
  return results;
}

}  // namespace shearbox::protocol
