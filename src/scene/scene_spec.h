// SceneSpec: the backend-neutral description of one run, one-to-one with the scene file.
//
// Plain structs in SI units (metre, second, kilogram, newton, pascal, radian). Every field says
// its unit and its default. The parser (scene_parser.h) fills these from JSON, validates them
// completely and applies the similarity scale; after that `scale.alpha` is 1 and every value is
// the one that will be simulated. Engines compile a SceneSpec into their own runtime state and
// never see JSON.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace shearbox::scene {

using Vec3 = std::array<double, 3>;
// Unit quaternion, stored (w, x, y, z). It rotates template-frame vectors into the space frame.
using Quat = std::array<double, 4>;

struct Material {
  std::string name;
  // A rigid material does not deform: a contact with it uses only the other side's constants.
  bool rigid = false;
  double density = 0.0;          // kg/m^3; required unless rigid (then 0 and unused)
  double youngs_modulus = 0.0;   // Pa; required unless rigid
  double poisson_ratio = 0.3;    // dimensionless, in (-1, 0.5); default 0.3 (NOTES.md)
  bool operator==(const Material&) const = default;
};

// Contact parameters of a pair of materials, symmetric in (material_a, material_b).
struct Interaction {
  std::string material_a;
  std::string material_b;
  double friction = 0.0;     // Coulomb coefficient, >= 0; required
  double restitution = 0.0;  // normal coefficient of restitution, in (0, 1]; required
  bool operator==(const Interaction&) const = default;
};

// One sphere of a clump template, in units of the clump's diameter D.
struct TemplateSphere {
  Vec3 centre{0.0, 0.0, 0.0};  // units of D, in the template frame
  double diameter = 1.0;       // units of D, > 0
  bool operator==(const TemplateSphere&) const = default;
};

// A clump template. Either a pair {pair_overlap: o}: two spheres of diameter 1 (units of D) whose
// centres are (1 - o) apart along the template x axis, centred on the origin; or an explicit list
// of spheres. The parser always fills `spheres`; `pair_overlap` is kept to print the scene back.
struct ClumpTemplate {
  std::string name;
  std::optional<double> pair_overlap;  // in [0, 1); when set, spheres was generated from it
  std::vector<TemplateSphere> spheres;
  bool operator==(const ClumpTemplate&) const = default;
};

enum class BodyShape { sphere, clump };

// An explicitly placed body.
struct Body {
  BodyShape shape = BodyShape::sphere;
  std::string template_name;  // clump only: key of clump_templates
  double radius = 0.0;        // m; sphere only
  double diameter = 0.0;      // m; clump only: the clump's D (template lengths are multiplied by it)
  std::string material;
  Vec3 position{0.0, 0.0, 0.0};  // m; clump: where the template origin is placed
  Quat orientation{1.0, 0.0, 0.0, 0.0};  // template frame -> space frame; default identity
  Vec3 velocity{0.0, 0.0, 0.0};          // m/s; default 0
  Vec3 angular_velocity{0.0, 0.0, 0.0};  // rad/s, space frame; default 0
  bool operator==(const Body&) const = default;
};

// An infinite plane. Particles live on the side the normal points to.
struct Wall {
  std::string name;
  std::string material;
  Vec3 point{0.0, 0.0, 0.0};     // m, a point of the plane
  Vec3 normal{0.0, 0.0, 1.0};    // unit after parsing (the parser normalises a non-zero vector)
  Vec3 velocity{0.0, 0.0, 0.0};  // m/s, prescribed translation; default 0
  bool operator==(const Wall&) const = default;
};

enum class SizeDistributionKind { uniform, constant };

// Diameter distribution of a generated population: D drawn in [min_factor, max_factor] * mean.
struct SizeDistribution {
  double mean = 0.0;        // m, > 0; required
  double min_factor = 0.8;  // > 0; default 0.8 (Table 1)
  double max_factor = 1.2;  // >= min_factor; default 1.2 (Table 1)
  SizeDistributionKind distribution = SizeDistributionKind::uniform;  // default uniform in D
  bool operator==(const SizeDistribution&) const = default;
};

// A generated population of clumps (or spheres), inserted at random without overlap.
struct ParticlePopulation {
  std::string template_name;  // key of clump_templates, or "sphere" for single spheres
  std::string material;
  SizeDistribution diameter;
  // Exactly one of count and total_mass is given in the file. The parser keeps what was given.
  std::optional<std::int64_t> count;   // number of particles, > 0
  std::optional<double> total_mass;    // kg, > 0: particles are drawn until this mass is reached
  // Axis-aligned box the particles are inserted in, m. Required by the free protocol; the
  // direct_shear protocol inserts into the shear box and refuses a region.
  std::optional<std::array<Vec3, 2>> insertion_region;  // {min, max}
  bool operator==(const ParticlePopulation&) const = default;
};

// The direct shear box, origin at the centre of the shear plane, z up, shear along x.
//   z = +upper_height + gap/2 ... top of the upper box (the plate starts there)
//   z = gap/2 ... bottom edge of the upper box, z = -gap/2 ... top edge of the lower box
//   z = -(lower_height + gap/2) ... bottom of the lower box
struct ShearBox {
  double length = 0.0;        // m, along x; required
  double width = 0.0;         // m, along y; required
  double upper_height = 0.0;  // m; required
  double lower_height = 0.0;  // m; required
  double gap = 0.0;           // m, between the halves; required, smaller than the smallest sphere
  double plate_mass = 0.0;    // kg, the floating top plate (W_P = plate_mass g); required
  std::string side_wall_material;  // required
  std::string cover_material;      // top plate and bottom of the lower box; required
  bool operator==(const ShearBox&) const = default;
};

enum class ProtocolType { free, direct_shear };

// How the direct_shear protocol packs the box before loading (its stage "growth" does either).
//   growth  particles inserted small inside the closed box grow to full size, then settle
//   pour    particles inserted at full size in a column over the box fall into it, then settle
enum class PackingMethod { growth, pour };

// The upper side walls rise half an upper height above the upper box's top (shear_box.h): the
// plate is not held higher than them in growth.
inline constexpr double kMaxGrowthHeadroom = 0.5;

// With packing "pour" only settle_time applies (the particles are inserted at full size).
struct GrowthStage {
  double initial_size_factor = 0.5;  // insertion size / final size, in (0, 1]; default 0.5
  double duration = 0.5;             // s, linear growth from initial to full size; default 0.5
  double settle_time = 0.1;          // s, at full size before loading; default 0.1
  // Where the plate is held while the particles are inserted and grow: this fraction of
  // upper_height above the upper box's top, in [0, kMaxGrowthHeadroom]; default 0, the closed box.
  // A packing that outgrows the closed box is pressed against the plate and stores the energy
  // that throws the plate when a light load frees it; 0.5 (the side walls' top) leaves it room.
  double headroom = 0.0;
  bool operator==(const GrowthStage&) const = default;
};

// Packing "pour": the column the particles are inserted in stands on the box's footprint, from
// the bottom of the lower box up to height_factor times the box's interior height (bottom of the
// lower box to top of the upper box); the upper box's side walls and the plate start at its top.
// The tallest pour column, in box interior heights: a taller one would only lengthen the fall
// and raise the impact speed sqrt(2 g h) on the packing.
inline constexpr double kMaxPourHeightFactor = 20.0;

struct PourStage {
  double height_factor = 4.0;  // column height / box interior height, in (1, 20]; default 4
  double duration = 0.3;       // s, the fall before growth.settle_time of settling, > 0; default 0.3
  bool operator==(const PourStage&) const = default;
};

struct LoadingStage {
  // The plate is first lowered onto the packing, then the load rises linearly from 0 to P.
  double ramp_duration = 0.02;            // s; default 0.02
  // Steady state: kinetic energy per particle below this fraction of m g D (m, D the mean
  // particle mass and diameter) and the plate speed below this fraction of sqrt(g D).
  double kinetic_energy_fraction = 1e-4;  // default 1e-4
  double plate_speed_fraction = 1e-3;     // default 1e-3
  double min_duration = 0.05;             // s; default 0.05
  double max_duration = 2.0;              // s; the stage ends here even if not steady; default 2
  bool operator==(const LoadingStage&) const = default;
};

// How the plate holds the sample during shear (loading is always under the constant load P):
//   constant_load       (CNL, ASTM D3080) the plate floats under P (top_plate.h)
//   constant_volume     (CV) the plate is held at its height after loading; F_N is measured
//   constant_stiffness  (CNS) the plate floats under P + k (z_plate - z0), z0 its height when
//                       shear starts: a spring of stiffness k between plate and a fixed frame
enum class NormalControl { constant_load, constant_volume, constant_stiffness };

struct Protocol {
  ProtocolType type = ProtocolType::free;
  double duration = 0.0;  // s; free protocol only; required there
  // direct_shear only:
  double normal_load = 0.0;         // N, P on the top plate; required
  double shear_velocity = 0.0;      // m/s, of the lower box along +x; required
  double shear_displacement = 0.0;  // m, S; required
  std::array<double, 2> average_window{0.0, 0.0};  // m of shear displacement [from, to]; required
  PackingMethod packing = PackingMethod::growth;  // default growth
  GrowthStage growth;
  PourStage pour;  // packing "pour" only
  LoadingStage loading;
  NormalControl normal_control = NormalControl::constant_load;  // default constant_load
  double normal_stiffness = 0.0;  // N/m, k of constant_stiffness, >= 0; required there, refused otherwise
  // The residual figures average the records of the last residual_fraction of S, in (0, 1]; default 0.2.
  double residual_fraction = 0.2;
  bool operator==(const Protocol&) const = default;
};

// The paper's similarity rules (NOTES.md): length ~ alpha, time ~ alpha^(1/2), mass ~ alpha^3.
struct Scale {
  double alpha = 1.0;  // > 0; default 1; after parsing always 1 (the scale is already applied)
  bool operator==(const Scale&) const = default;
};

enum class ContactLaw { hertz_mindlin, linear };
enum class RotationScheme { splitting, paper_euler };
enum class MassPropertiesMethod { voxel, exact };

// The time step as a fraction of the critical one when the scene gives neither time_step nor
// time_step_fraction.
inline constexpr double kDefaultTimeStepFraction = 0.2;

struct DemNumerics {
  // Exactly one of time_step and time_step_fraction is used; if neither is given,
  // time_step_fraction takes its default.
  std::optional<double> time_step;           // s, > 0
  std::optional<double> time_step_fraction;  // of the critical step, in (0, 1]; default 0.2 (results/tradeoff)
  bool force_time_step = false;  // allow a time step above the critical one; default false
  // Overlap (fraction of the smaller radius) at which the critical step's stiffness is taken.
  double reference_overlap = 0.1;  // default 0.1
  ContactLaw contact_law = ContactLaw::hertz_mindlin;
  RotationScheme rotation_scheme = RotationScheme::splitting;
  // Verlet skin as a fraction of the smallest sphere radius (no absolute length in the engine).
  double neighbour_skin = 0.5;  // default 0.5
  // The rebuilds move the skin to balance the candidates' cost against the rebuilds'
  // (neighbour_list.h, neighbour_rebuild_due), from neighbour_skin at the first; no result changes.
  bool adaptive_skin = true;  // default true
  int threads = 0;              // OpenMP threads; 0 = the OpenMP default
  MassPropertiesMethod mass_properties = MassPropertiesMethod::voxel;
  double voxel_resolution = 20.0;  // voxels per smallest sphere diameter (h = D_min / N); default 20
  bool operator==(const DemNumerics&) const = default;
};

// Bullet's contact model: rigid velocity constraints, or Bullet's implicit linear spring-dashpot
// on the normal (btCollisionObject::setContactStiffnessAndDamping) mapped from E and e as the DEM's
// linear law (docs/bullet.md).
enum class BulletContact { rigid, soft };

// The Bullet backend's solver settings (docs/bullet.md). Bullet runs in units of the median
// sphere diameter D, sqrt(D/g) and rho D^3; every value here is given in SI or dimensionless.
struct BulletNumerics {
  double time_step = 1.0e-4;  // s, > 0; default 1e-4 (sqrt(D/g) / 240 for the paper's D = 5.5 mm)
  int solver_iterations = 50;        // sequential-impulse sweeps per step, >= 1; default 50 (results/tradeoff)
  // Positional recovery apart from the velocities (rigid contacts; soft ones never split). Its
  // position pass solves the normal rows only, never friction, so a loaded packing slides: default false.
  bool split_impulse = false;
  double warm_start_factor = 0.85;   // in [0, 1]; 0 = no warm starting; default 0.85 (Bullet's)
  int friction_directions = 2;       // 1 or 2; default 2
  // Soft by default: on the quick scene's 8 packings the rigid mode's peak friction fell outside
  // the packing spread (docs/bullet.md, "Rigid or soft").
  BulletContact contact = BulletContact::soft;
  double erp = 0.2;                  // error reduction parameter, in [0, 1]; default 0.2 (Bullet's)
  // Friction direction along the sliding velocity (else a fixed tangent basis); default true.
  bool velocity_dependent_friction_direction = true;
  // Soft contacts: overlap (fraction of the smaller radius) where k = 2 E* sqrt(R* d_ref) is taken.
  double reference_overlap = 0.1;  // in (0, 1); default 0.1
  bool operator==(const BulletNumerics&) const = default;
};

struct Numerics {
  DemNumerics dem;
  BulletNumerics bullet;
  bool operator==(const Numerics&) const = default;
};

struct Output {
  double interval = 0.0;  // s of simulated time between records; 0 = every 100th step; default 0
  bool bodies = false;    // write bodies.csv; default false
  bool walls = false;     // write walls.csv; default false
  bool operator==(const Output&) const = default;
};

struct SceneSpec {
  std::uint64_t seed = 0;             // default 0
  Vec3 gravity{0.0, 0.0, -9.81};      // m/s^2; default (0, 0, -9.81)
  std::vector<Material> materials;    // sorted by name
  std::vector<Interaction> interactions;
  std::vector<ClumpTemplate> clump_templates;  // sorted by name
  std::vector<Body> bodies;
  std::vector<Wall> walls;
  std::vector<ParticlePopulation> particles;
  std::optional<ShearBox> shear_box;  // required by the direct_shear protocol
  Protocol protocol;
  Scale scale;
  Numerics numerics;
  Output output;
  bool operator==(const SceneSpec&) const = default;

  const Material* find_material(const std::string& name) const;
  const ClumpTemplate* find_template(const std::string& name) const;
  // The interaction of two materials in either order, or nullptr.
  const Interaction* find_interaction(const std::string& a, const std::string& b) const;
};

}  // namespace shearbox::scene
