// print_scene: SceneSpec -> JSON in the scene schema, every default written out, so the printed
// scene is the complete record of a run and reads back equal.
#include <fmt/format.h>

#include "scene/content_hash.h"
#include "scene/json_reader.h"
#include "scene/scene_names.h"
#include "scene/scene_parser.h"
#include "scene/scene_writer.h"

namespace shearbox::scene {

namespace {

template <typename Enum, std::size_t N>
Json name_json(const NameTable<Enum, N>& table, Enum value) {
  return std::string(name_of(table, value));
}

Json material_json(const Material& material) {
  if (material.rigid) return Json{{"rigid", true}};
  return Json{{"rigid", false},
              {"density", material.density},
              {"youngs_modulus", material.youngs_modulus},
              {"poisson_ratio", material.poisson_ratio}};
}

Json interaction_json(const Interaction& interaction) {
  return Json{{"materials", {interaction.material_a, interaction.material_b}},
              {"friction", interaction.friction},
              {"restitution", interaction.restitution}};
}

Json template_json(const ClumpTemplate& clump_template) {
  if (clump_template.pair_overlap) return Json{{"pair_overlap", *clump_template.pair_overlap}};
  Json spheres = Json::array();
  for (const auto& sphere : clump_template.spheres)
    spheres.push_back(Json{{"center", sphere.centre}, {"diameter", sphere.diameter}});
  return Json{{"spheres", spheres}};
}

Json wall_json(const Wall& wall) {
  return Json{{"name", wall.name},
              {"material", wall.material},
              {"point", wall.point},
              {"normal", wall.normal},
              {"velocity", wall.velocity}};
}

Json population_json(const ParticlePopulation& population) {
  const SizeDistribution& size = population.diameter;
  Json json{{"template", population.template_name},
            {"material", population.material},
            {"diameter",
             {{"mean", size.mean},
              {"min_factor", size.min_factor},
              {"max_factor", size.max_factor},
              {"distribution", name_json(kDistributionNames, size.distribution)}}}};
  if (population.count) json["count"] = *population.count;
  if (population.total_mass) json["total_mass"] = *population.total_mass;
  if (population.insertion_region)
    json["insertion_region"] = Json{{"min", (*population.insertion_region)[0]}, {"max", (*population.insertion_region)[1]}};
  return json;
}

Json shear_box_json(const ShearBox& box) {
  return Json{{"length", box.length},
              {"width", box.width},
              {"upper_height", box.upper_height},
              {"lower_height", box.lower_height},
              {"gap", box.gap},
              {"plate_mass", box.plate_mass},
              {"side_wall_material", box.side_wall_material},
              {"cover_material", box.cover_material}};
}

Json protocol_json(const Protocol& protocol) {
  Json json{{"type", name_json(kProtocolNames, protocol.type)}};
  if (protocol.type == ProtocolType::free) {
    json["duration"] = protocol.duration;
    return json;
  }
  json["normal_load"] = protocol.normal_load;
  json["shear_velocity"] = protocol.shear_velocity;
  json["shear_displacement"] = protocol.shear_displacement;
  json["average_window"] = protocol.average_window;
  json["packing"] = name_json(kPackingNames, protocol.packing);
  json["growth"] = Json{{"initial_size_factor", protocol.growth.initial_size_factor},
                        {"duration", protocol.growth.duration},
                        {"settle_time", protocol.growth.settle_time}};
  // Written only where set, so that the scenes (and their hashes: packing identities, sweeps)
  // written before the key existed keep theirs.
  if (protocol.growth.headroom != 0.0) json["growth"]["headroom"] = protocol.growth.headroom;
  if (protocol.packing == PackingMethod::pour)
    json["pour"] = Json{{"height_factor", protocol.pour.height_factor}, {"duration", protocol.pour.duration}};
  json["loading"] = Json{{"kinetic_energy_fraction", protocol.loading.kinetic_energy_fraction},
                         {"plate_speed_fraction", protocol.loading.plate_speed_fraction},
                         {"ramp_duration", protocol.loading.ramp_duration},
                         {"min_duration", protocol.loading.min_duration},
                         {"max_duration", protocol.loading.max_duration}};
  json["normal_control"] = name_json(kNormalControlNames, protocol.normal_control);
  if (protocol.normal_control == NormalControl::constant_stiffness) json["normal_stiffness"] = protocol.normal_stiffness;
  json["residual_fraction"] = protocol.residual_fraction;
  return json;
}

Json dem_json(const DemNumerics& dem) {
  Json json;
  if (dem.time_step) json["time_step"] = *dem.time_step;
  if (dem.time_step_fraction) json["time_step_fraction"] = *dem.time_step_fraction;
  json["force_time_step"] = dem.force_time_step;
  json["reference_overlap"] = dem.reference_overlap;
  json["contact_law"] = name_json(kContactLawNames, dem.contact_law);
  json["rotation_scheme"] = name_json(kRotationSchemeNames, dem.rotation_scheme);
  json["neighbour_skin"] = dem.neighbour_skin;
  json["adaptive_skin"] = dem.adaptive_skin;
  json["threads"] = dem.threads;
  json["mass_properties"] = name_json(kMassPropertiesNames, dem.mass_properties);
  json["voxel_resolution"] = dem.voxel_resolution;
  return json;
}

Json bullet_json(const BulletNumerics& bullet) {
  Json json;
  json["time_step"] = bullet.time_step;
  json["solver_iterations"] = bullet.solver_iterations;
  json["split_impulse"] = bullet.split_impulse;
  json["warm_start_factor"] = bullet.warm_start_factor;
  json["friction_directions"] = bullet.friction_directions;
  json["contact"] = name_json(kBulletContactNames, bullet.contact);
  json["erp"] = bullet.erp;
  json["velocity_dependent_friction_direction"] = bullet.velocity_dependent_friction_direction;
  json["reference_overlap"] = bullet.reference_overlap;
  return json;
}

// Each element of `items` converted by `to_json`, as a JSON array.
template <typename T, typename Convert>
Json array_json(const std::vector<T>& items, Convert to_json) {
  Json json = Json::array();
  for (const auto& item : items) json.push_back(to_json(item));
  return json;
}

// A name -> value object of named items (materials, templates).
template <typename T, typename Convert>
Json named_json(const std::vector<T>& items, Convert to_json) {
  Json json = Json::object();
  for (const auto& item : items) json[item.name] = to_json(item);
  return json;
}

}  // namespace

Json body_json(const Body& body) {
  Json json;
  if (body.shape == BodyShape::sphere) {
    json["shape"] = kSphereTemplate;
    json["radius"] = body.radius;
  } else {
    json["template"] = body.template_name;
    json["diameter"] = body.diameter;
  }
  json["material"] = body.material;
  json["position"] = body.position;
  if (body.shape == BodyShape::clump) json["orientation"] = body.orientation;
  json["velocity"] = body.velocity;
  json["angular_velocity"] = body.angular_velocity;
  return json;
}


std::string print_scene(const SceneSpec& scene) {
  Json json;
  json["seed"] = scene.seed;
  json["gravity"] = scene.gravity;
  json["scale"] = Json{{"alpha", scene.scale.alpha}};
  json["materials"] = named_json(scene.materials, material_json);
  json["interactions"] = array_json(scene.interactions, interaction_json);
  json["clump_templates"] = named_json(scene.clump_templates, template_json);
  json["bodies"] = array_json(scene.bodies, body_json);
  json["walls"] = array_json(scene.walls, wall_json);
  json["particles"] = array_json(scene.particles, population_json);
  if (scene.shear_box) json["shear_box"] = shear_box_json(*scene.shear_box);
  json["protocol"] = protocol_json(scene.protocol);
  json["numerics"] = Json{{"dem", dem_json(scene.numerics.dem)}, {"bullet", bullet_json(scene.numerics.bullet)}};
  json["output"] = Json{{"interval", scene.output.interval},
                        {"bodies", scene.output.bodies},
                        {"walls", scene.output.walls}};
  return json.dump(2);
}

std::string scene_hash(const SceneSpec& scene) { return ContentHash().add(print_scene(scene)).hex(); }

}  // namespace shearbox::scene
