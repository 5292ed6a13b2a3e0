#include "scene/scene_reader.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>

#include "scene/scene_names.h"

namespace shearbox::scene {

namespace {

using End = Range::End;

// Keeps the field's default when the value is absent or invalid.
template <typename T>
void set_if(const std::optional<T>& value, T& field) {
  if (value) field = *value;
}

template <std::size_t N>
double norm(const std::array<double, N>& vector) {
  double sum = 0.0;
  for (const double component : vector) sum += component * component;
  return std::sqrt(sum);
}

// v / |v|, except that a vector already unit to rounding (|v| within 4 ulp of 1; one division
// always lands within 2) is kept as it is. This makes normalising idempotent, so a printed
// scene reads back bit for bit.
template <std::size_t N>
std::array<double, N> normalised(std::array<double, N> vector) {
  const double length = norm(vector);
  if (std::abs(length - 1.0) <= 4.0 * std::numeric_limits<double>::epsilon()) return vector;
  for (double& component : vector) component /= length;
  return vector;
}

Material read_material(const std::string& name, const ValueReader& value) {
  ObjectReader reader(value);
  Material material{.name = name};
  set_if(reader.optional("rigid").boolean(), material.rigid);
  if (material.rigid) {
    for (const char* key : {"density", "youngs_modulus", "poisson_ratio"})
      reader.refuse(key, "not used by a rigid material");
    return material;
  }
  set_if(reader.required("density").number(greater_than(0.0)), material.density);
  set_if(reader.required("youngs_modulus").number(greater_than(0.0)), material.youngs_modulus);
  set_if(reader.optional("poisson_ratio").number(interval(-1.0, End::open, 0.5, End::open)),
         material.poisson_ratio);
  return material;
}

std::vector<Material> read_materials(const ValueReader& value) {
  ObjectReader reader(value);
  std::vector<Material> materials;
  for (const auto& [name, member] : reader.members()) materials.push_back(read_material(name, member));
  std::sort(materials.begin(), materials.end(),
            [](const Material& a, const Material& b) { return a.name < b.name; });
  return materials;
}

Interaction read_interaction(const ValueReader& value) {
  ObjectReader reader(value);
  Interaction interaction;
  const ValueReader names = reader.required("materials");
  if (names.present()) {
    if (names.json()->is_array() && names.json()->size() == 2) {
      const auto elements = names.elements();
      set_if(elements[0].string(), interaction.material_a);
      set_if(elements[1].string(), interaction.material_b);
    } else {
      names.fail("must be an array of two material names (got " + quote_value(*names.json()) + ")");
    }
  }
  set_if(reader.required("friction").number(at_least(0.0)), interaction.friction);
  set_if(reader.required("restitution").number(interval(0.0, End::open, 1.0, End::closed)),
         interaction.restitution);
  return interaction;
}

TemplateSphere read_template_sphere(const ValueReader& value) {
  ObjectReader reader(value);
  TemplateSphere sphere;
  set_if(reader.required("center").vec3(), sphere.centre);
  set_if(reader.required("diameter").number(greater_than(0.0)), sphere.diameter);
  return sphere;
}

ClumpTemplate read_template(const std::string& name, const ValueReader& value) {
  ObjectReader reader(value);
  ClumpTemplate clump_template;
  clump_template.name = name;
  if (name == kSphereTemplate)
    reader.fail("the name \"sphere\" is reserved (it means a single sphere in particles)");
  const ValueReader overlap = reader.optional("pair_overlap");
  const ValueReader spheres = reader.optional("spheres");
  if (!reader.is_object()) return clump_template;
  if (overlap.present() == spheres.present()) {
    reader.fail("needs exactly one of pair_overlap and spheres");
    return clump_template;
  }
  if (overlap.present()) {
    clump_template.pair_overlap = overlap.number(interval(0.0, End::closed, 1.0, End::open));
    if (clump_template.pair_overlap) clump_template.spheres = pair_template_spheres(*clump_template.pair_overlap);
    return clump_template;
  }
  for (const auto& element : spheres.elements()) clump_template.spheres.push_back(read_template_sphere(element));
  if (spheres.json()->is_array() && spheres.json()->empty()) spheres.fail("must list at least one sphere");
  return clump_template;
}

std::vector<ClumpTemplate> read_templates(const ValueReader& value) {
  ObjectReader reader(value);
  std::vector<ClumpTemplate> templates;
  for (const auto& [name, member] : reader.members()) templates.push_back(read_template(name, member));
  std::sort(templates.begin(), templates.end(),
            [](const ClumpTemplate& a, const ClumpTemplate& b) { return a.name < b.name; });
  return templates;
}

// A quaternion [w, x, y, z] whose norm is 1 within 1e-6, normalised.
std::optional<Quat> read_orientation(const ValueReader& value) {
  constexpr double kUnitTolerance = 1e-6;
  const auto components = value.numbers(4);
  if (!components) return std::nullopt;
  const Quat quaternion{(*components)[0], (*components)[1], (*components)[2], (*components)[3]};
  const double length = norm(quaternion);
  if (std::abs(length - 1.0) > kUnitTolerance) {
    value.fail("must be a unit quaternion [w, x, y, z] within 1e-6 (got norm " + format_number(length) + ")");
    return std::nullopt;
  }
  return normalised(quaternion);
}


Wall read_wall(const ValueReader& value) {
  ObjectReader reader(value);
  Wall wall;
  set_if(reader.required("name").string(), wall.name);
  set_if(reader.required("material").string(), wall.material);
  set_if(reader.required("point").vec3(), wall.point);
  const ValueReader normal = reader.required("normal");
  if (const auto direction = normal.vec3()) {
    if (norm(*direction) > 0.0)
      wall.normal = normalised(*direction);
    else
      normal.fail("must not be the zero vector");
  }
  set_if(reader.optional("velocity").vec3(), wall.velocity);
  return wall;
}

SizeDistribution read_size_distribution(const ValueReader& value) {
  ObjectReader reader(value);
  SizeDistribution size;
  set_if(reader.required("mean").number(greater_than(0.0)), size.mean);
  set_if(reader.optional("min_factor").number(greater_than(0.0)), size.min_factor);
  const ValueReader max_factor = reader.optional("max_factor");
  set_if(max_factor.number(greater_than(0.0)), size.max_factor);
  if (size.max_factor < size.min_factor)
    max_factor.fail("must be >= min_factor (" + format_number(size.min_factor) + ") (got " +
                    format_number(size.max_factor) + ")");
  set_if(reader.optional("distribution").choice<SizeDistributionKind>(kDistributionNames), size.distribution);
  return size;
}

std::array<Vec3, 2> read_region(const ValueReader& value) {
  ObjectReader reader(value);
  std::array<Vec3, 2> region{};
  set_if(reader.required("min").vec3(), region[0]);
  const ValueReader max = reader.required("max");
  set_if(max.vec3(), region[1]);
  for (std::size_t axis = 0; axis < 3; ++axis) {
    if (max.present() && region[1][axis] <= region[0][axis]) {
      max.fail("must exceed min in every component");
      break;
    }
  }
  return region;
}

ParticlePopulation read_population(const ValueReader& value) {
  ObjectReader reader(value);
  ParticlePopulation population;
  set_if(reader.required("template").string(), population.template_name);
  set_if(reader.required("material").string(), population.material);
  population.diameter = read_size_distribution(reader.required("diameter"));
  const ValueReader count = reader.optional("count");
  const ValueReader total_mass = reader.optional("total_mass");
  population.count = count.integer(1);
  population.total_mass = total_mass.number(greater_than(0.0));
  if (reader.is_object() && count.present() == total_mass.present())
    reader.fail("needs exactly one of count and total_mass");
  if (const ValueReader region = reader.optional("insertion_region"); region.present())
    population.insertion_region = read_region(region);
  return population;
}

// One population object, or a list of them.
std::vector<ParticlePopulation> read_particles(const ValueReader& value, ScenePointers& pointers) {
  std::vector<ParticlePopulation> populations;
  if (!value.present()) return populations;
  if (value.json()->is_array()) {
    for (const auto& element : value.elements()) {
      pointers.populations.push_back(element.pointer());
      populations.push_back(read_population(element));
    }
    return populations;
  }
  if (!value.json()->is_object()) {
    value.fail("must be a population object or an array of them (got " + quote_value(*value.json()) + ")");
    return populations;
  }
  pointers.populations.push_back(value.pointer());
  populations.push_back(read_population(value));
  return populations;
}

ShearBox read_shear_box(const ValueReader& value) {
  ObjectReader reader(value);
  ShearBox box;
  set_if(reader.required("length").number(greater_than(0.0)), box.length);
  set_if(reader.required("width").number(greater_than(0.0)), box.width);
  set_if(reader.required("upper_height").number(greater_than(0.0)), box.upper_height);
  set_if(reader.required("lower_height").number(greater_than(0.0)), box.lower_height);
  set_if(reader.required("gap").number(at_least(0.0)), box.gap);
  // A massless plate has no dynamics (its law divides by the mass): refused, not a NaN plate.
  set_if(reader.required("plate_mass").number(greater_than(0.0)), box.plate_mass);
  set_if(reader.required("side_wall_material").string(), box.side_wall_material);
  set_if(reader.required("cover_material").string(), box.cover_material);
  return box;
}

GrowthStage read_growth(const ValueReader& value) {
  ObjectReader reader(value);
  GrowthStage growth;
  set_if(reader.optional("initial_size_factor").number(interval(0.0, End::open, 1.0, End::closed)),
         growth.initial_size_factor);
  set_if(reader.optional("duration").number(at_least(0.0)), growth.duration);
  set_if(reader.optional("settle_time").number(at_least(0.0)), growth.settle_time);
  set_if(reader.optional("headroom").number(interval(0.0, End::closed, kMaxGrowthHeadroom, End::closed)),
         growth.headroom);
  return growth;
}

PourStage read_pour(const ValueReader& value) {
  ObjectReader reader(value);
  PourStage pour;
  set_if(reader.optional("height_factor").number(interval(1.0, End::open, kMaxPourHeightFactor, End::closed)),
         pour.height_factor);
  set_if(reader.optional("duration").number(greater_than(0.0)), pour.duration);
  return pour;
}

LoadingStage read_loading(const ValueReader& value) {
  ObjectReader reader(value);
  LoadingStage loading;
  set_if(reader.optional("kinetic_energy_fraction").number(greater_than(0.0)), loading.kinetic_energy_fraction);
  set_if(reader.optional("plate_speed_fraction").number(greater_than(0.0)), loading.plate_speed_fraction);
  set_if(reader.optional("ramp_duration").number(at_least(0.0)), loading.ramp_duration);
  set_if(reader.optional("min_duration").number(at_least(0.0)), loading.min_duration);
  const ValueReader max_duration = reader.optional("max_duration");
  set_if(max_duration.number(at_least(0.0)), loading.max_duration);
  if (loading.max_duration < loading.min_duration)
    max_duration.fail("must be >= min_duration (" + format_number(loading.min_duration) + ") (got " +
                      format_number(loading.max_duration) + ")");
  return loading;
}

// The keys of each protocol type; each type refuses the other's.
constexpr std::array<const char*, 1> kFreeProtocolKeys{"duration"};
constexpr std::array<const char*, 11> kDirectShearKeys{
    "normal_load", "shear_velocity", "shear_displacement", "average_window",   "packing",          "growth",
    "pour",        "loading",        "normal_control",     "normal_stiffness", "residual_fraction"};

// The normal control of the shear stage; normal_stiffness belongs to constant_stiffness only.
void read_normal_control(ObjectReader& reader, Protocol& protocol) {
  const ValueReader control = reader.optional("normal_control");
  const auto mode = control.choice<NormalControl>(kNormalControlNames);
  set_if(mode, protocol.normal_control);
  if (protocol.normal_control == NormalControl::constant_stiffness)
    set_if(reader.required("normal_stiffness").number(at_least(0.0)), protocol.normal_stiffness);
  else if (control.present() && !mode)  // an invalid mode (already reported): the stiffness shows its own issues
    reader.optional("normal_stiffness").number(at_least(0.0));
  else
    reader.refuse("normal_stiffness", std::string("only used by normal_control \"constant_stiffness\" (normal_control is \"") +
                                          std::string(name_of(kNormalControlNames, protocol.normal_control)) + "\")");
  set_if(reader.optional("residual_fraction").number(interval(0.0, End::open, 1.0, End::closed)),
         protocol.residual_fraction);
}

void read_direct_shear(ObjectReader& reader, Protocol& protocol) {
  set_if(reader.required("normal_load").number(at_least(0.0)), protocol.normal_load);
  set_if(reader.required("shear_velocity").number(greater_than(0.0)), protocol.shear_velocity);
  set_if(reader.required("shear_displacement").number(greater_than(0.0)), protocol.shear_displacement);
  const ValueReader window = reader.required("average_window");
  if (const auto ends = window.numbers(2, at_least(0.0))) {
    protocol.average_window = {(*ends)[0], (*ends)[1]};
    // An invalid shear_displacement (left 0) has its own issue and bounds nothing here.
    const bool within_displacement =
        protocol.shear_displacement <= 0.0 || protocol.average_window[1] <= protocol.shear_displacement;
    if (!(protocol.average_window[0] < protocol.average_window[1] && within_displacement))
      window.fail("must satisfy 0 <= from < to <= shear_displacement (" +
                  format_number(protocol.shear_displacement) + ") (got " + quote_value(*window.json()) + ")");
  }
  const ValueReader packing = reader.optional("packing");
  const auto method = packing.choice<PackingMethod>(kPackingNames);
  set_if(method, protocol.packing);
  protocol.growth = read_growth(reader.optional("growth"));
  // A pour block with a packing that is not "pour" is a key of the other variant; with an
  // invalid packing (already reported) it is read, so its own issues show too.
  if (protocol.packing == PackingMethod::pour || (packing.present() && !method))
    protocol.pour = read_pour(reader.optional("pour"));
  else
    reader.refuse("pour", "only used by packing \"pour\" (packing is \"growth\")");
  protocol.loading = read_loading(reader.optional("loading"));
  read_normal_control(reader, protocol);
}

Protocol read_protocol(const ValueReader& value) {
  ObjectReader reader(value);
  Protocol protocol;
  const auto type = reader.required("type").choice<ProtocolType>(kProtocolNames);
  if (!type) {
    reader.accept_all();
    return protocol;
  }
  protocol.type = *type;
  if (protocol.type == ProtocolType::free) {
    set_if(reader.required("duration").number(greater_than(0.0)), protocol.duration);
    for (const char* key : kDirectShearKeys) reader.refuse(key, "only used by the direct_shear protocol");
  } else {
    read_direct_shear(reader, protocol);
    for (const char* key : kFreeProtocolKeys) reader.refuse(key, "only used by the free protocol");
  }
  return protocol;
}

DemNumerics read_dem(const ValueReader& value) {
  ObjectReader reader(value);
  DemNumerics dem;
  dem.time_step = reader.optional("time_step").number(greater_than(0.0));
  const ValueReader fraction = reader.optional("time_step_fraction");
  dem.time_step_fraction = fraction.number(interval(0.0, End::open, 1.0, End::closed));
  if (reader.has("time_step") && fraction.present()) fraction.fail("give time_step or time_step_fraction, not both");
  if (!reader.has("time_step") && !fraction.present()) dem.time_step_fraction = kDefaultTimeStepFraction;
  set_if(reader.optional("force_time_step").boolean(), dem.force_time_step);
  set_if(reader.optional("reference_overlap").number(interval(0.0, End::open, 1.0, End::open)),
         dem.reference_overlap);
  set_if(reader.optional("contact_law").choice<ContactLaw>(kContactLawNames), dem.contact_law);
  set_if(reader.optional("rotation_scheme").choice<RotationScheme>(kRotationSchemeNames), dem.rotation_scheme);
  set_if(reader.optional("neighbour_skin").number(greater_than(0.0)), dem.neighbour_skin);
  set_if(reader.optional("adaptive_skin").boolean(), dem.adaptive_skin);
  const ValueReader threads = reader.optional("threads");
  if (const auto count = threads.integer(0)) {
    if (*count <= INT_MAX)
      dem.threads = static_cast<int>(*count);
    else
      threads.fail("must be <= " + std::to_string(INT_MAX) + " (got " + std::to_string(*count) + ")");
  }
  set_if(reader.optional("mass_properties").choice<MassPropertiesMethod>(kMassPropertiesNames),
         dem.mass_properties);
  // At most 1000^3 = 1e9 voxels for a clump's mass properties.
  set_if(reader.optional("voxel_resolution").number(interval(4.0, End::closed, 1000.0, End::closed)),
         dem.voxel_resolution);
  return dem;
}

BulletNumerics read_bullet(const ValueReader& value) {
  ObjectReader reader(value);
  BulletNumerics bullet;
  set_if(reader.optional("time_step").number(greater_than(0.0)), bullet.time_step);
  const ValueReader iterations = reader.optional("solver_iterations");
  if (const auto count = iterations.integer(1)) {
    if (*count <= 10000)
      bullet.solver_iterations = static_cast<int>(*count);
    else
      iterations.fail("must be <= 10000 (got " + std::to_string(*count) + ")");
  }
  set_if(reader.optional("split_impulse").boolean(), bullet.split_impulse);
  set_if(reader.optional("warm_start_factor").number(interval(0.0, End::closed, 1.0, End::closed)),
         bullet.warm_start_factor);
  const ValueReader directions = reader.optional("friction_directions");
  if (const auto count = directions.integer(1)) {
    if (*count <= 2)
      bullet.friction_directions = static_cast<int>(*count);
    else
      directions.fail("must be 1 or 2 (got " + std::to_string(*count) + ")");
  }
  set_if(reader.optional("contact").choice<BulletContact>(kBulletContactNames), bullet.contact);
  set_if(reader.optional("erp").number(interval(0.0, End::closed, 1.0, End::closed)), bullet.erp);
  set_if(reader.optional("velocity_dependent_friction_direction").boolean(),
         bullet.velocity_dependent_friction_direction);
  set_if(reader.optional("reference_overlap").number(interval(0.0, End::open, 1.0, End::open)),
         bullet.reference_overlap);
  return bullet;
}

Numerics read_numerics(const ValueReader& value) {
  ObjectReader reader(value);
  Numerics numerics;
  numerics.dem = read_dem(reader.optional("dem"));
  numerics.bullet = read_bullet(reader.optional("bullet"));
  return numerics;
}

Output read_output(const ValueReader& value) {
  ObjectReader reader(value);
  Output output;
  set_if(reader.optional("interval").number(at_least(0.0)), output.interval);
  set_if(reader.optional("bodies").boolean(), output.bodies);
  set_if(reader.optional("walls").boolean(), output.walls);
  return output;
}

Scale read_scale(const ValueReader& value) {
  ObjectReader reader(value);
  Scale scale;
  set_if(reader.optional("alpha").number(greater_than(0.0)), scale.alpha);
  return scale;
}

// Reads each element of an optional array with `read_element`.
template <typename Read>
auto read_list(const ValueReader& value, Read read_element) {
  std::vector<decltype(read_element(value))> items;
  for (const auto& element : value.elements()) items.push_back(read_element(element));
  return items;
}

}  // namespace

Body read_body(const ValueReader& value) {
  ObjectReader reader(value);
  Body body;
  const ValueReader shape = reader.optional("shape");
  const ValueReader template_name = reader.optional("template");
  if (!reader.is_object()) return body;
  if (shape.present() == template_name.present()) {
    reader.fail("needs exactly one of shape (\"sphere\") and template");
    reader.accept_all();
    return body;
  }
  set_if(reader.required("material").string(), body.material);
  set_if(reader.required("position").vec3(), body.position);
  set_if(reader.optional("velocity").vec3(), body.velocity);
  set_if(reader.optional("angular_velocity").vec3(), body.angular_velocity);
  if (shape.present()) {
    constexpr std::array<std::pair<std::string_view, BodyShape>, 1> kShapes{{{kSphereTemplate, BodyShape::sphere}}};
    shape.choice<BodyShape>(kShapes);
    body.shape = BodyShape::sphere;
    set_if(reader.required("radius").number(greater_than(0.0)), body.radius);
    for (const char* key : {"diameter", "orientation"}) reader.refuse(key, "only used by a template body");
    return body;
  }
  body.shape = BodyShape::clump;
  set_if(template_name.string(), body.template_name);
  set_if(reader.required("diameter").number(greater_than(0.0)), body.diameter);
  set_if(read_orientation(reader.optional("orientation")), body.orientation);
  reader.refuse("radius", "only used by a sphere body (shape \"sphere\"); a template body has a diameter");
  return body;
}

std::vector<TemplateSphere> pair_template_spheres(double overlap) {
  const double half_distance = (1.0 - overlap) / 2.0;
  return {TemplateSphere{.centre = {-half_distance, 0.0, 0.0}, .diameter = 1.0},
          TemplateSphere{.centre = {half_distance, 0.0, 0.0}, .diameter = 1.0}};
}

SceneSpec read_scene(const Json& document, IssueList& issues, ScenePointers& pointers) {
  ObjectReader root(ValueReader(&document, "", issues));
  SceneSpec scene;
  set_if(root.optional("seed").unsigned_integer(), scene.seed);
  set_if(root.optional("gravity").vec3(), scene.gravity);
  scene.scale = read_scale(root.optional("scale"));
  scene.materials = read_materials(root.optional("materials"));
  scene.interactions = read_list(root.optional("interactions"), read_interaction);
  scene.clump_templates = read_templates(root.optional("clump_templates"));
  scene.bodies = read_list(root.optional("bodies"), read_body);
  scene.walls = read_list(root.optional("walls"), read_wall);
  scene.particles = read_particles(root.optional("particles"), pointers);
  if (const ValueReader box = root.optional("shear_box"); box.present()) scene.shear_box = read_shear_box(box);
  scene.protocol = read_protocol(root.required("protocol"));
  scene.numerics = read_numerics(root.optional("numerics"));
  scene.output = read_output(root.optional("output"));
  return scene;
}

}  // namespace shearbox::scene
