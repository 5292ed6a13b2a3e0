#include "liggghts/liggghts_deck.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "liggghts/liggghts_materials.h"
#include "protocol/shear_box.h"
#include "protocol/world_builder.h"
#include "scene/scene_parser.h"

namespace shearbox::liggghts {
namespace {

// Bins of a uniform size distribution: one template per bin (LIGGGHTS draws from a discrete list).
constexpr int kSizeBins = 5;
// The servo plate's proportional gain: a load error of 1/kServoGain of the target moves it at
// vel_max. On tiny.json kp = 1 left the plate 13 % under the load in shear (it could not follow
// the dilation); 5 with the integral term holds it within 0.3 %.
constexpr double kServoGain = 5.0;
// Steps in which the plate's target force rises to P + W_P over the ramp.
constexpr int kRampSteps = 10;

// LIGGGHTS wants prime seeds above 10000; the k-th prime from the scene seed's own start.
std::int64_t prime_seed(std::uint64_t seed, int k) {
  auto is_prime = [](std::int64_t n) {
    for (std::int64_t d = 2; d * d <= n; ++d)
      if (n % d == 0) return false;
    return true;
  };
  std::int64_t n = 100003 + static_cast<std::int64_t>(seed % 1000000) * 1000 + 37 * k;
  while (!is_prime(n)) ++n;
  return n;
}

// A panel as two triangles, facing along its normal.
void write_panel_stl(const protocol::WallDefinition& wall, const Eigen::Vector3d& centre,
                     const std::filesystem::path& path) {
  const Eigen::Vector3d u = wall.axis_u * wall.half_length_u;
  const Eigen::Vector3d v = wall.normal.cross(wall.axis_u) * wall.half_length_v;
  const std::array<Eigen::Vector3d, 4> corner{centre - u - v, centre + u - v, centre + u + v, centre - u + v};
  std::ofstream out(path);
  out << "solid " << wall.name << "\n";
  for (const auto& triangle : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
    out << fmt::format(" facet normal {:.17g} {:.17g} {:.17g}\n  outer loop\n", wall.normal.x(), wall.normal.y(),
                       wall.normal.z());
    for (const int i : triangle)
      out << fmt::format("   vertex {:.17g} {:.17g} {:.17g}\n", corner[i].x(), corner[i].y(), corner[i].z());
    out << "  endloop\n endfacet\n";
  }
  out << "endsolid " << wall.name << "\n";
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

struct SizeBin {
  double diameter;       // m, the bin's D: (mean of D^3 over the bin)^(1/3), so its mass is the bin's mean
  double mass_fraction;  // of the population
};

// Equal-number bins of the size distribution (uniform in D), each represented by its mean mass.
std::vector<SizeBin> size_bins(const scene::SizeDistribution& distribution) {
  const double lo = distribution.mean * distribution.min_factor;
  const double hi = distribution.mean * distribution.max_factor;
  if (distribution.distribution == scene::SizeDistributionKind::constant || hi <= lo)
    return {{distribution.mean, 1.0}};
  std::vector<SizeBin> bins;
  double total = 0.0;
  for (int k = 0; k < kSizeBins; ++k) {
    const double a = lo + (hi - lo) * k / kSizeBins, b = lo + (hi - lo) * (k + 1) / kSizeBins;
    const double mean_cube = (std::pow(b, 4) - std::pow(a, 4)) / (4.0 * (b - a));  // E[D^3] over [a, b]
    bins.push_back({std::cbrt(mean_cube), mean_cube});
    total += mean_cube;
  }
  for (SizeBin& bin : bins) bin.mass_fraction /= total;
  return bins;
}

}  // namespace

std::string force_record_file(const std::string& stage) { return "records/" + stage + "_forces.txt"; }
std::string state_record_file(const std::string& stage) { return "records/" + stage + "_state.txt"; }

LiggghtsDeck write_liggghts_deck(const scene::SceneSpec& scene, const protocol::DirectShearWorld& world,
                                 double time_step, const std::filesystem::path& directory) {
  const protocol::WorldDefinition& definition = world.built;
  const scene::ShearBox& box = *scene.shear_box;
  const scene::Protocol& protocol = scene.protocol;
  const scene::ParticlePopulation& population = scene.particles.front();
  const protocol::ShearBoxLevels levels = protocol::shear_box_levels(box);
  const double column_top = protocol::fill_top(box, protocol);
  std::filesystem::create_directories(directory / "meshes");
  std::filesystem::create_directories(directory / "records");

  LiggghtsDeck deck;
  deck.path = directory / kDeckFile;
  deck.steps_per_record = std::max<std::int64_t>(1, std::llround(scene.output.interval / time_step));
  const auto steps = [&](double duration) { return std::max<std::int64_t>(1, std::llround(duration / time_step)); };

  // Materials: atom type = scene material index + 1.
  const std::size_t types = definition.materials.size();
  const int particle_type = protocol::material_index(scene, population.material) + 1;
  const double density = definition.materials[static_cast<std::size_t>(particle_type - 1)].density;

  // The box: every panel but the plate is a fixed mesh (the lower box's move in shear); the plate
  // is the servo, written at z = 0 and moved onto the packing when loading starts.
  std::string fixed_meshes;
  int fixed_count = 0;
  for (std::size_t w = 0; w < definition.walls.size(); ++w) {
    const protocol::WallDefinition& wall = definition.walls[w];
    deck.wall_names.push_back(wall.name);
    const bool plate = static_cast<int>(w) == world.walls.plate;
    write_panel_stl(wall, plate ? Eigen::Vector3d(wall.point.x(), wall.point.y(), 0.0) : wall.point,
                    directory / "meshes" / (wall.name + ".stl"));
    if (!plate) {
      fixed_meshes += " w_" + wall.name;
      ++fixed_count;
    }
  }

  // The domain: the column and the flanges with a margin of a box length; spheres beyond it are lost
  // (counted: they have left the box).
  double reach_x = 0.5 * box.length;
  for (const auto& wall : definition.walls) reach_x = std::max(reach_x, std::abs(wall.point.x()) + wall.half_length_u);
  const double margin = box.length;
  const double upper_wall_top = definition.walls[static_cast<std::size_t>(world.walls.upper_x_minus)].point.z() +
                                definition.walls[static_cast<std::size_t>(world.walls.upper_x_minus)].half_length_v;

  // Particle templates: one per size bin, with the exact mass properties of src/clump in the
  // body (principal) frame, so LIGGGHTS's template frame is the body frame.
  const protocol::BodyFactory factory(scene);
  const std::vector<SizeBin> bins = size_bins(population.diameter);
  double smallest_radius = 1e300;
  std::string templates, distribution;
  double mean_body_mass = 0.0;
  for (std::size_t k = 0; k < bins.size(); ++k) {
    const protocol::BodyDefinition body = factory.make(population.template_name, bins[k].diameter, particle_type - 1,
                                                       density, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity());
    deck.spheres_per_body = static_cast<std::int64_t>(body.sphere_count());
    std::string spheres;
    for (std::size_t s = 0; s < body.sphere_count(); ++s) {
      const Eigen::Vector3d offset = body.sphere_offset(s);
      spheres += fmt::format(" {:.17g} {:.17g} {:.17g} {:.17g}", offset.x(), offset.y(), offset.z(),
                             body.sphere_radius(s));
      smallest_radius = std::min(smallest_radius, body.sphere_radius(s));
    }
    const Eigen::Vector3d& I = body.principal_moments;
    templates += fmt::format(
        "fix template{} all particletemplate/multisphere {} atom_type {} density constant {:.17g} nspheres {} "
        "ntry 1000000 spheres{} type {} mass {:.17g} inertia_tensor {:.17g} 0 0 {:.17g} 0 {:.17g} use_density\n",
        k + 1, prime_seed(scene.seed, static_cast<int>(k) + 1), particle_type, density, body.sphere_count(),
        spheres, k + 1, body.mass, I.x(), I.y(), I.z());
    distribution += fmt::format(" template{} {:.17g}", k + 1, bins[k].mass_fraction);
    mean_body_mass += body.mass / static_cast<double>(bins.size());  // equal numbers per bin
  }

  const double g = definition.gravity.norm();
  const Eigen::Vector3d g_direction = g > 0.0 ? Eigen::Vector3d(definition.gravity / g) : Eigen::Vector3d(0, 0, -1);
  const double skin = scene.numerics.dem.neighbour_skin * smallest_radius;  // m, the DEM's neighbour skin
  const double plate_weight = box.plate_mass * g;
  const double target = protocol.normal_load + plate_weight;  // N, P + W_P
  // The servo (docs/liggghts.md), its PID law capped at vel_max:
  //   v_z = vel_max (kp e + ki integral of e dt),  e = (F_z - F_target) / F_target,
  // F_z the particles' force on the plate. vel_max keeps the plate well inside the neighbour skin
  // per step (LIGGGHTS requires vel_max < skin / (2 dt)); kp (kServoGain) and ki = kp / ramp_duration.
  const double vel_max = std::min(0.25 * skin / time_step, 0.1 * std::sqrt(g * population.diameter.mean));
  const double kp = kServoGain;
  const double integral_time = protocol.loading.ramp_duration > 0.0 ? protocol.loading.ramp_duration
                                                                     : 10.0 * scene.output.interval;
  const double ki = kp / integral_time;  // 1/s: the integral term removes the proportional band's offset
  const std::int64_t record = deck.steps_per_record;
  const double D = population.diameter.mean;
  const double ke_threshold = protocol.loading.kinetic_energy_fraction * mean_body_mass * g * D;  // J per body
  const double plate_speed_threshold = protocol.loading.plate_speed_fraction * std::sqrt(g * D);  // m/s
  deck.shear_steps = steps(protocol.shear_displacement / protocol.shear_velocity);

  std::string s;
  s += fmt::format(
      "# shearbox direct shear for LIGGGHTS-PUBLIC 3.8, written by shearbox {} from scene {}\n"
      "# docs/liggghts.md: how each scene value maps. Units SI.\n"
      "units si\natom_style sphere\natom_modify map array sort 0 0\nboundary f f f\nnewton off\n"
      "communicate single vel yes\nprocessors * * 1\n"
      "region domain block {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} units box\n"
      "create_box {} domain\nneighbor {:.17g} bin\nneigh_modify delay 0\n",
      SHEARBOX_VERSION, scene::scene_hash(scene), -reach_x - margin, reach_x + margin, -0.5 * box.width - margin,
      0.5 * box.width + margin, levels.bottom - margin, std::max(upper_wall_top, column_top) + margin, types, skin);
  s += liggghts_contact_model(definition);
  s += fmt::format("timestep {:.17g}\n", time_step);
  s += fmt::format("fix gravity all gravity {:.17g} vector {:.17g} {:.17g} {:.17g}\n", g, g_direction.x(),
                   g_direction.y(), g_direction.z());
  s += "# the box (meshes/*.stl); the plate is added when loading starts\n";
  for (std::size_t w = 0; w < definition.walls.size(); ++w) {
    if (static_cast<int>(w) == world.walls.plate) continue;
    const protocol::WallDefinition& wall = definition.walls[w];
    s += fmt::format("fix w_{} all mesh/surface/stress file meshes/{}.stl type {}\n", wall.name, wall.name,
                     wall.material + 1);
  }
  s += fmt::format("fix box_walls all wall/gran model hertz tangential history mesh n_meshes {} meshes{} limitForce on\n",
                   fixed_count, fixed_meshes);
  s += "# clump templates, one per size bin (mass fractions of equal-number bins)\n" + templates;
  s += fmt::format("fix sizes all particledistribution/discrete {} {}{}\n", prime_seed(scene.seed, 0), bins.size(),
                   distribution);
  s += fmt::format(
      "region column block {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} units box\n"
      "fix insert all insert/pack seed {} distributiontemplate sizes insert_every once overlapcheck yes all_in yes "
      "particles_in_region {} region column ntry_mc 10000\n"
      "fix bodies all multisphere\n",
      -0.5 * box.length, 0.5 * box.length, -0.5 * box.width, 0.5 * box.width, levels.bottom, column_top,
      prime_seed(scene.seed, 99), *population.count);

  // Measurements: sphere-sphere contacts, r^3 above the shear plane and in all, the box's inside.
  s += fmt::format(
      "compute ke all ke/multisphere update_on_run_end yes\ncompute contacts all contact/atom\ncompute contact_sum all reduce sum c_contacts\n"
      "compute radius all property/atom radius\nvariable r3 atom c_radius*c_radius*c_radius\nvariable r3_above atom v_r3*(z>0)\n"
      "compute r3 all reduce sum v_r3 v_r3_above\n"
      "variable plate_z equal {:.17g}\n"
      "variable now equal time\nvariable box_shift equal 0\n"
      "variable in_box atom (abs(y)<{:.17g})*(((z>=0)*(z<=v_plate_z)*(abs(x)<{:.17g}))+((z<0)*(z>={:.17g})*(abs(x-v_box_shift)<{:.17g})))\n"
      "compute in_box all reduce sum v_in_box\n"
      "variable spheres equal atoms\ncompute z_max all reduce update_on_run_end yes max z\nvariable contacts equal c_contact_sum/2\n"
      "thermo_style custom step time atoms c_ke v_plate_z\nthermo_modify lost ignore norm no\nthermo {}\n",
      column_top, 0.5 * box.width,
      0.5 * box.length, levels.bottom, 0.5 * box.length, 10 * record);
  std::string force_values;
  for (std::size_t w = 0; w < definition.walls.size(); ++w)
    force_values += fmt::format(" f_w_{0}[1] f_w_{0}[2] f_w_{0}[3]", definition.walls[w].name);
  const std::string state_values = " v_plate_z c_ke v_spheres c_in_box v_contacts c_r3[2] c_r3[1]";
  const auto begin_records = [&](const std::string& stage) {
    return fmt::format(
        "print \"shearbox-stage {0}\"\n"
        "fix {0}_forces all ave/time 1 {1} {1}{2} file {3}\n"
        "fix {0}_state all ave/time {1} 1 {1}{4} file {5}\n",
        stage, record, force_values, force_record_file(stage), state_values, state_record_file(stage));
  };
  const auto end_records = [](const std::string& stage) {
    return fmt::format("unfix {0}_forces\nunfix {0}_state\n", stage);
  };

  // growth: the pour. The plate is not there yet: its force columns read a zero-force stand-in.
  s += "# growth (the pour)\nrun 1\n";
  s += "variable zero equal 0\n";
  // The plate's columns before the servo exists: placeholders the reader ignores (stage growth).
  std::string growth_forces;
  for (std::size_t w = 0; w < definition.walls.size(); ++w)
    growth_forces += static_cast<int>(w) == world.walls.plate
                         ? std::string(" v_zero v_zero v_zero")
                         : fmt::format(" f_w_{0}[1] f_w_{0}[2] f_w_{0}[3]", definition.walls[w].name);
  s += fmt::format(
      "print \"shearbox-stage growth\"\n"
      "fix growth_forces all ave/time 1 {0} {0}{1} file {2}\n"
      "fix growth_state all ave/time {0} 1 {0}{3} file {4}\n",
      record, growth_forces, force_record_file("growth"), state_values, state_record_file("growth"));
  s += fmt::format("run {}\n", steps(protocol.pour.duration + protocol.growth.settle_time) - 1);
  s += end_records("growth");

  // loading: the servo plate on the highest sphere. LIGGGHTS takes one mesh wall fix, so the box's
  // is made anew with the plate (the wall contacts' tangential history restarts here).
  s += fmt::format(
      "# loading\nvariable top equal c_z_max+{:.17g}\nvariable plate_start equal ${{top}}\n"
      "fix plate all mesh/surface/stress/servo file meshes/plate.stl type {} move 0 0 ${{plate_start}} "
      "com 0 0 ${{plate_start}} ctrlPV force axis 0 0 1 target_val {:.17g} vel_max {:.17g} kp {:.17g} ki {:.17g}\n"
      "unfix box_walls\n"
      "fix box_walls all wall/gran model hertz tangential history mesh n_meshes {} meshes{} plate limitForce on\n"
      "variable plate_z equal f_plate[9]\n",
      population.diameter.mean * population.diameter.max_factor * 0.5,
      definition.walls[static_cast<std::size_t>(world.walls.plate)].material + 1, -target / kRampSteps, vel_max, kp, ki,
      fixed_count + 1, fixed_meshes);
  {
    // The plate's forces are those of the servo mesh, named w_plate in the records.
    std::string loading_forces;
    for (std::size_t w = 0; w < definition.walls.size(); ++w)
      loading_forces += static_cast<int>(w) == world.walls.plate
                            ? std::string(" f_plate[1] f_plate[2] f_plate[3]")
                            : fmt::format(" f_w_{0}[1] f_w_{0}[2] f_w_{0}[3]", definition.walls[w].name);
    force_values = loading_forces;
  }
  s += begin_records("loading");
  const std::int64_t ramp = steps(protocol.loading.ramp_duration);
  for (int k = 1; k <= kRampSteps; ++k)
    s += fmt::format("fix_modify plate servo/target_val {:.17g}\nrun {}\n", -target * k / kRampSteps,
                     std::max<std::int64_t>(1, ramp / kRampSteps));
  const std::int64_t min_more = std::max<std::int64_t>(0, steps(protocol.loading.min_duration) - ramp);
  if (min_more > 0) s += fmt::format("run {}\n", min_more);
  // Steady state at a record: kinetic energy per body and the plate's speed over the last record.
  s += fmt::format(
      "variable loading_records equal {}\nvariable record loop ${{loading_records}}\nlabel loading_loop\n"
      "variable z_before equal ${{plate_z}}\nrun {}\n"
      "variable plate_speed equal abs(v_plate_z-${{z_before}})/{:.17g}\n"
      "variable ke_per_body equal c_ke/(v_spheres/{})\n"
      "if \"${{ke_per_body}} < {:.17g} && ${{plate_speed}} < {:.17g}\" then \"print 'shearbox-loading-converged'\" "
      "\"jump SELF loading_done\"\n"
      "next record\njump SELF loading_loop\nlabel loading_done\n",
      std::max<std::int64_t>(1, (steps(protocol.loading.max_duration) - ramp - min_more) / record), record,
      static_cast<double>(record) * time_step, deck.spheres_per_body, ke_threshold, plate_speed_threshold);
  s += end_records("loading");
  s += "print \"shearbox-plate-after-loading ${plate_z}\"\n";

  // shear: the lower box and its flange move along +x.
  s += "# shear\nvariable shear_start equal ${now}\nvariable step_now equal step\n"
       "print \"shearbox-shear-start ${step_now}\"\n";
  s += fmt::format("variable box_shift equal {:.17g}*(time-${{shear_start}})\n", protocol.shear_velocity);
  for (const int w : world.walls.lower_box())
    s += fmt::format("fix move_{0} all move/mesh mesh w_{0} linear {1:.17g} 0 0\n",
                     definition.walls[static_cast<std::size_t>(w)].name, protocol.shear_velocity);
  s += begin_records("shear");
  s += fmt::format("run {}\n", deck.shear_steps);
  s += end_records("shear");
  s += "print \"shearbox-done\"\n";

  std::ofstream out(deck.path);
  out << s;
  if (!out) throw std::runtime_error("cannot write " + deck.path.string());
  return deck;
}

}  // namespace shearbox::liggghts
