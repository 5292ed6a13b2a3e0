#include "liggghts/liggghts_elementary.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "core/time_step.h"
#include "liggghts/liggghts_materials.h"

namespace shearbox::liggghts {
namespace {

// LIGGGHTS wants prime seeds above 10000 (the clump's template, its distribution, its insertion).
constexpr std::int64_t kTemplateSeed = 15485863, kDistributionSeed = 32452843, kInsertionSeed = 49979687;
// The clump is inserted in a cube of this half width (a fraction of its smallest radius; LIGGGHTS
// cannot find the volume of a much smaller region) about a point kInsertionLift of it above its
// defined place, so clear of the floor; it then settles with the case.
constexpr double kInsertionHalfWidth = 0.1;
constexpr double kInsertionLift = 0.15;
constexpr const char* kCaseDeck = "in.case";
constexpr const char* kCaseLog = "liggghts.log";

std::string vector_text(const Eigen::Vector3d& v) { return fmt::format("{:.17g} {:.17g} {:.17g}", v.x(), v.y(), v.z()); }

// "zplane 0.0" and the like for an axis-aligned plane (LIGGGHTS's primitive walls).
std::string primitive_plane(const protocol::WallDefinition& wall) {
  if (wall.shape != protocol::WallShape::plane) throw std::logic_error("LIGGGHTS elementary decks take planes only");
  for (int axis = 0; axis < 3; ++axis)
    if (std::abs(std::abs(wall.normal[axis]) - 1.0) < 1e-12)
      return fmt::format("{}plane {:.17g}", "xyz"[axis], wall.point[axis]);
  throw std::logic_error("LIGGGHTS elementary decks take axis-aligned planes only: " + wall.name);
}

std::string case_folder(std::size_t index, protocol::ElementaryKind kind) {
  static constexpr const char* names[] = {"drop", "oblique", "incline-stick", "incline-slide", "column"};
  return fmt::format("{:02d}-{}", index + 1, names[static_cast<int>(kind)]);
}

// The spheres of the world: one atom each (a body of one sphere), its mass the body's.
std::string sphere_atoms(const protocol::WorldDefinition& world) {
  std::string s;
  for (std::size_t b = 0; b < world.bodies.size(); ++b) {
    const protocol::BodyDefinition& body = world.bodies[b];
    const double r = body.sphere_radius(0);
    const std::size_t id = b + 1;
    s += fmt::format("create_atoms {} single {} units box\n", body.material + 1, vector_text(body.position));
    s += fmt::format("set atom {} diameter {:.17g}\nset atom {} density {:.17g}\n", id, 2.0 * r, id,
                     body.mass / (4.0 / 3.0 * std::numbers::pi * r * r * r));
    if (!body.velocity.isZero())
      s += fmt::format("set atom {0} vx {1:.17g}\nset atom {0} vy {2:.17g}\nset atom {0} vz {3:.17g}\n", id,
                       body.velocity.x(), body.velocity.y(), body.velocity.z());
    if (!body.angular_velocity.isZero())
      s += fmt::format("set atom {0} omegax {1:.17g}\nset atom {0} omegay {2:.17g}\nset atom {0} omegaz {3:.17g}\n", id,
                       body.angular_velocity.x(), body.angular_velocity.y(), body.angular_velocity.z());
  }
  return s + "fix integrate all nve/sphere\n";
}

// One clump at rest: a multisphere template in world axes (the spheres about the centre of mass,
// the inertia tensor R I R^T), inserted once at its centre of mass.
std::string clump_body(const protocol::WorldDefinition& world) {
  const protocol::BodyDefinition& body = world.bodies.front();
  if (!body.velocity.isZero() || !body.angular_velocity.isZero())
    throw std::logic_error("LIGGGHTS elementary decks insert a clump at rest");
  const Eigen::Matrix3d rotation = body.orientation.normalized().toRotationMatrix();
  const Eigen::Matrix3d inertia = rotation * body.principal_moments.asDiagonal() * rotation.transpose();
  std::string spheres;
  for (std::size_t s = 0; s < body.sphere_count(); ++s)
    spheres += fmt::format(" {} {:.17g}", vector_text(rotation * body.sphere_offset(s)), body.sphere_radius(s));
  const double smallest = body.smallest_sphere_radius();
  const double density = world.materials[static_cast<std::size_t>(body.material)].density;
  const Eigen::Vector3d centre = body.position + Eigen::Vector3d(0.0, 0.0, kInsertionLift * smallest);
  const double half = kInsertionHalfWidth * smallest;
  return fmt::format(
      "fix template all particletemplate/multisphere {} atom_type {} density constant {:.17g} nspheres {} ntry 1000000 "
      "spheres{} type 1 mass {:.17g} inertia_tensor {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} use_density\n"
      "fix distribution all particledistribution/discrete {} 1 template 1.0\n"
      "region insertion block {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} units box\n"
      "fix insert all insert/pack seed {} distributiontemplate distribution insert_every once overlapcheck no "
      "orientation template all_in no particles_in_region 1 region insertion ntry_mc 100000\n"
      "fix bodies all multisphere\n",
      kTemplateSeed, body.material + 1, density, body.sphere_count(), spheres, body.mass, inertia(0, 0),
      inertia(0, 1), inertia(0, 2), inertia(1, 1), inertia(1, 2), inertia(2, 2), kDistributionSeed,
      centre.x() - half, centre.x() + half, centre.y() - half, centre.y() + half, centre.z() - half,
      centre.z() + half, kInsertionSeed);
}

std::size_t atom_count(const protocol::WorldDefinition& world) {
  std::size_t n = 0;
  for (const protocol::BodyDefinition& body : world.bodies) n += body.sphere_count();
  return n;
}

// "x[1]+x[2]+..." over every atom (LIGGGHTS forbids group functions with fix multisphere).
std::string atom_sum(const std::string& field, const protocol::WorldDefinition& world) {
  std::string sum;
  for (std::size_t id = 1; id <= atom_count(world); ++id) sum += fmt::format("{}{}[{}]", id > 1 ? "+" : "", field, id);
  return sum;
}

struct CaseDeck {
  std::string text;
  double time_step = 0.0;  // s
};

// The deck of one case: the world, then its schedule and its `shearbox-observe` prints.
CaseDeck case_deck(const protocol::ElementaryCase& c, const scene::DemNumerics& numerics) {
  const protocol::WorldDefinition& world = c.world;
  const core::ContactTable contacts(world.materials, world.interactions, numerics.contact_law);
  const double dt =
      core::chosen_time_step(numerics, core::critical_time_step(world, contacts, numerics.reference_overlap).limit);
  const bool clump = world.bodies.size() == 1 && world.bodies.front().sphere_count() > 1;
  for (const protocol::BodyDefinition& body : world.bodies)
    if (!clump && body.sphere_count() != 1)
      throw std::logic_error("LIGGGHTS elementary decks take single spheres or one clump");

  // The domain: the bodies and the planes, with room for the bodies' travel over the case.
  double smallest = std::numeric_limits<double>::infinity(), largest_reach = 0.0, fastest = 0.0;
  Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), high = -low;
  for (const protocol::BodyDefinition& body : world.bodies) {
    for (std::size_t s = 0; s < body.sphere_count(); ++s) {
      smallest = std::min(smallest, body.sphere_radius(s));
      largest_reach = std::max(largest_reach, body.sphere_offset(s).norm() + body.sphere_radius(s));
    }
    low = low.cwiseMin(body.position);
    high = high.cwiseMax(body.position);
    fastest = std::max(fastest, body.velocity.norm());
  }
  for (const protocol::WallDefinition& wall : world.walls) {
    low = low.cwiseMin(wall.point);
    high = high.cwiseMax(wall.point);
  }
  const double span = c.settle + c.duration;
  const double margin = fastest * span + 0.5 * world.gravity.norm() * span * span + 4.0 * largest_reach;
  low.array() -= margin;
  high.array() += margin;

  std::string s = "# a shearbox elementary case (src/protocol/elementary_cases.h) for LIGGGHTS-PUBLIC 3.8, written by "
                  "adapters/liggghts/liggghts_elementary.cpp. Units SI.\n"
                  "units si\natom_style sphere\natom_modify map array sort 0 0\nboundary f f f\nnewton off\n"
                  "communicate single vel yes\n";
  s += fmt::format("region domain block {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} units box\n", low.x(), high.x(),
                   low.y(), high.y(), low.z(), high.z());
  s += fmt::format("create_box {} domain\nneighbor {:.17g} bin\nneigh_modify delay 0\n", world.materials.size(),
                   numerics.neighbour_skin * smallest);
  s += liggghts_contact_model(world);
  s += fmt::format("timestep {:.17g}\n", dt);
  const double g = world.gravity.norm();
  if (g > 0.0) s += fmt::format("fix gravity all gravity {:.17g} vector {}\n", g, vector_text(world.gravity / g));
  // Wall 0 (the floor) stores its force on the spheres: the force on the floor is minus their sum.
  for (std::size_t w = 0; w < world.walls.size(); ++w)
    s += fmt::format("fix wall{} all wall/gran {} primitive type {} {}{} limitForce on\n", w, kWallModel,
                     world.walls[w].material + 1, primitive_plane(world.walls[w]), w == 0 ? " store_force yes" : "");
  s += clump ? clump_body(world) : sphere_atoms(world);

  // What is printed is evaluated between runs: the computes it uses are in the thermo output,
  // which LIGGGHTS makes on a run's last step, so they are current.
  s += "variable now equal time\nvariable step_now equal step\n";
  const auto steps = [dt](double duration) { return std::llround(duration / dt); };
  switch (c.kind) {
    case protocol::ElementaryKind::drop:
    case protocol::ElementaryKind::oblique:
      s += "compute spin all property/atom omegax omegay omegaz\n"
           "variable wx equal c_spin[1][1]\nvariable wy equal c_spin[1][2]\nvariable wz equal c_spin[1][3]\n"
           "variable vx1 equal vx[1]\nvariable vy1 equal vy[1]\nvariable vz1 equal vz[1]\nvariable z1 equal z[1]\n"
           "thermo_style custom step time atoms v_wx v_wy v_wz\nthermo_modify lost ignore norm no\nthermo 0\n";
      s += fmt::format("run {}\n", std::max<std::int64_t>(1, steps(c.duration)));
      s += "print \"shearbox-observe ${vx1} ${vy1} ${vz1} ${wx} ${wy} ${wz} ${z1} ${step_now}\"\n";
      break;
    case protocol::ElementaryKind::incline_stick:
    case protocol::ElementaryKind::incline_slide:
      // The mean of the spheres' centres (atoms 1..n), a point of the body: along the slope it
      // drifts and accelerates as the centre of mass while the clump does not turn.
      s += fmt::format("variable xc equal ({})/{}\nvariable vxc equal ({})/{}\n", atom_sum("x", world), atom_count(world),
                       atom_sum("vx", world), atom_count(world));
      s += "thermo_style custom step time atoms\nthermo_modify lost ignore norm no\nthermo 0\n";
      s += fmt::format("run {}\n", steps(c.settle));
      s += "print \"shearbox-observe-start ${now} ${xc} ${vxc}\"\n";
      s += fmt::format("run {}\n", steps(c.duration));
      s += "print \"shearbox-observe ${now} ${xc} ${vxc} ${step_now}\"\n";
      break;
    case protocol::ElementaryKind::column:
      s += "compute ke all ke\ncompute rotation all erotate/sphere\ncompute floor all reduce sum f_force_wall0[3]\n"
           "variable energy equal c_ke+c_rotation\nvariable floor_z equal -c_floor\n"
           "thermo_style custom step time atoms v_energy v_floor_z\nthermo_modify lost ignore norm no\nthermo 0\n"
           "run 0\n";
      // As the in-process loop: while t < duration, a chunk, then stop once quiet. `pre no post
      // no`: the chunks continue one run without LIGGGHTS's set-up and statistics each time.
      s += fmt::format(
          "label chunk\nif \"${{now}} >= {:.17g}\" then \"jump SELF settled\"\nrun {} pre no post no\n"
          "if \"${{energy}} < {:.17g}\" then \"jump SELF settled\"\njump SELF chunk\nlabel settled\n",
          c.duration, std::max<std::int64_t>(1, steps(c.chunk)), c.quiet_energy);
      s += "print \"shearbox-observe ${floor_z} ${energy} ${step_now}\"\n";
      break;
  }
  return {s, dt};
}

// The numbers after `prefix` on the log's last line that starts with it.
std::vector<double> printed_numbers(const std::filesystem::path& log, const std::string& prefix, std::size_t count) {
  std::ifstream in(log);
  std::string line, found;
  while (std::getline(in, line))
    if (line.rfind(prefix + " ", 0) == 0) found = line.substr(prefix.size() + 1);
  std::istringstream numbers(found);
  std::vector<double> values;
  for (double v; numbers >> v;) values.push_back(v);
  if (values.size() != count)
    throw std::runtime_error(fmt::format("LIGGGHTS printed no `{}` line of {} numbers ({})", prefix, count, log.string()));
  return values;
}

}  // namespace

std::vector<protocol::ElementaryResult> run_liggghts_elementary_cases(const protocol::ElementaryParameters& parameters,
                                                                      const scene::DemNumerics& numerics,
                                                                      const LaunchOptions& launch,
                                                                      const std::filesystem::path& directory) {
  std::vector<protocol::ElementaryCase> cases = protocol::elementary_cases(parameters);
  std::vector<protocol::ElementaryResult> results;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    protocol::ElementaryCase& c = cases[i];
    const std::filesystem::path folder = directory / case_folder(i, c.kind);
    const auto start = std::chrono::steady_clock::now();
    try {
      const CaseDeck deck = case_deck(c, numerics);
      std::filesystem::create_directories(folder);
      std::ofstream(folder / kCaseDeck) << deck.text;
      run_liggghts(launch, folder / kCaseDeck, folder / kCaseLog);
      const std::filesystem::path log = folder / kCaseLog;
      protocol::ElementaryObservation seen;
      double steps = 0.0;
      if (c.kind == protocol::ElementaryKind::drop || c.kind == protocol::ElementaryKind::oblique) {
        const std::vector<double> v = printed_numbers(log, "shearbox-observe", 8);
        seen.velocity = {v[0], v[1], v[2]};
        seen.angular_velocity = {v[3], v[4], v[5]};
        // Left the floor: above it and moving away at the end (no gravity: it flies on once it has left).
        seen.completed = v[6] > c.world.bodies.front().sphere_radius(0) && v[2] > 0.0;
        steps = v[7];
      } else if (c.kind == protocol::ElementaryKind::column) {
        const std::vector<double> v = printed_numbers(log, "shearbox-observe", 3);
        seen.floor_force_z = v[0];
        seen.kinetic_energy = v[1];
        seen.completed = v[1] < c.quiet_energy;
        steps = v[2];
      } else {
        const std::vector<double> before = printed_numbers(log, "shearbox-observe-start", 3);
        const std::vector<double> after = printed_numbers(log, "shearbox-observe", 4);
        seen.drift = after[1] - before[1];
        seen.acceleration = (after[2] - before[2]) / (after[0] - before[0]);
        steps = after[3];
      }
      for (protocol::ElementaryResult& r : c.rows) {
        r.steps = static_cast<std::int64_t>(steps);
        r.time_step = deck.time_step;
        r.max_overlap_ratio = NAN;  // not measured on LIGGGHTS
      }
      protocol::set_measured(c, seen);
    } catch (const std::exception& error) {
      for (protocol::ElementaryResult& r : c.rows) {
        r.finished = false;
        r.note = error.what();
      }
    }
    const double wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (protocol::ElementaryResult& r : c.rows) {
      r.wall_time_s = wall_time;
      results.push_back(r);
    }
  }
  return results;
}

}  // namespace shearbox::liggghts
