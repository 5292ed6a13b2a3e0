#include "scene/scene_validation.h"

#include <algorithm>
#include <fmt/format.h>
#include <cstdint>
#include <map>
#include <numbers>
#include <string>

#include "scene/scene_names.h"

namespace shearbox::scene {

namespace {

std::string known_names(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) {
    if (!text.empty()) text += ", ";
    text += name;
  }
  return text.empty() ? "none defined" : "known: " + text;
}

// Checks the material a value names; returns it when it exists (nullptr otherwise: the issue
// is recorded, except for an empty name, which already failed as missing or mistyped).
const Material* check_material(const SceneSpec& scene, const std::string& name, const std::string& pointer,
                               IssueList& issues) {
  if (name.empty()) return nullptr;
  if (const Material* material = scene.find_material(name)) return material;
  std::vector<std::string> names;
  for (const auto& material : scene.materials) names.push_back(material.name);
  issues.add(pointer, "unknown material \"" + name + "\" (" + known_names(names) + ")");
  return nullptr;
}

// A body or a particle population moves and needs a mass: its material must be elastic.
void check_moving_material(const SceneSpec& scene, const std::string& name, const std::string& pointer,
                           IssueList& issues) {
  const Material* material = check_material(scene, name, pointer, issues);
  if (material && material->rigid)
    issues.add(pointer, "material \"" + name +
                            "\" is rigid: bodies and particles need a density and elastic constants "
                            "(two rigid materials cannot be in contact)");
}

void check_template(const SceneSpec& scene, const std::string& name, bool sphere_allowed,
                    const std::string& pointer, IssueList& issues) {
  if (name.empty() || scene.find_template(name) || (sphere_allowed && name == kSphereTemplate)) return;
  std::vector<std::string> names;
  if (sphere_allowed) names.emplace_back(kSphereTemplate);
  for (const auto& clump_template : scene.clump_templates) names.push_back(clump_template.name);
  issues.add(pointer, "unknown template \"" + name + "\" (" + known_names(names) + ")");
}

void check_references(const SceneSpec& scene, const ScenePointers& pointers, IssueList& issues) {
  for (std::size_t i = 0; i < scene.interactions.size(); ++i) {
    const Interaction& interaction = scene.interactions[i];
    const std::string names = child_pointer(child_pointer("/interactions", i), "materials");
    check_material(scene, interaction.material_a, child_pointer(names, 0), issues);
    check_material(scene, interaction.material_b, child_pointer(names, 1), issues);
    if (interaction.material_a.empty() || interaction.material_b.empty()) continue;
    // find_interaction returns the first interaction of the pair, in either order.
    const Interaction* first = scene.find_interaction(interaction.material_a, interaction.material_b);
    if (first != &interaction)
      issues.add(names, "duplicate pair (\"" + interaction.material_a + "\", \"" + interaction.material_b +
                            "\"), already given at " +
                            child_pointer("/interactions", static_cast<std::size_t>(first - scene.interactions.data())));
  }
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const Body& body = scene.bodies[i];
    const std::string pointer = child_pointer("/bodies", i);
    check_moving_material(scene, body.material, child_pointer(pointer, "material"), issues);
    if (body.shape == BodyShape::clump)
      check_template(scene, body.template_name, false, child_pointer(pointer, "template"), issues);
  }
  std::map<std::string, std::string> wall_names;  // name -> pointer of its first wall
  for (std::size_t i = 0; i < scene.walls.size(); ++i) {
    const Wall& wall = scene.walls[i];
    const std::string pointer = child_pointer("/walls", i);
    check_material(scene, wall.material, child_pointer(pointer, "material"), issues);
    if (wall.name.empty()) continue;
    const auto [first, inserted] = wall_names.emplace(wall.name, pointer);
    if (!inserted)
      issues.add(child_pointer(pointer, "name"), "duplicate wall name \"" + wall.name + "\" (also " + first->second + ")");
  }
  for (std::size_t i = 0; i < scene.particles.size(); ++i) {
    const ParticlePopulation& population = scene.particles[i];
    check_moving_material(scene, population.material, child_pointer(pointers.populations[i], "material"), issues);
    check_template(scene, population.template_name, true, child_pointer(pointers.populations[i], "template"), issues);
  }
  if (scene.shear_box) {
    check_material(scene, scene.shear_box->side_wall_material, "/shear_box/side_wall_material", issues);
    check_material(scene, scene.shear_box->cover_material, "/shear_box/cover_material", issues);
  }
}

// What each protocol requires and refuses.
void check_protocol_needs(const SceneSpec& scene, const ScenePointers& pointers, IssueList& issues) {
  const bool direct_shear = scene.protocol.type == ProtocolType::direct_shear;
  if (direct_shear && !scene.shear_box) issues.add("/shear_box", "is required by the direct_shear protocol");
  if (direct_shear && scene.particles.empty())
    issues.add("/particles", "the direct_shear protocol needs at least one particle population");
  if (!direct_shear && scene.shear_box) issues.add("/shear_box", "only used by the direct_shear protocol");
  for (std::size_t i = 0; i < scene.particles.size(); ++i) {
    const std::string region = child_pointer(pointers.populations[i], "insertion_region");
    const bool has_region = scene.particles[i].insertion_region.has_value();
    if (direct_shear && has_region)
      issues.add(region, "only used by the free protocol (direct_shear inserts into the shear box)");
    if (!direct_shear && !has_region) issues.add(region, "is required by the free protocol");
  }
}

// How many bodies or particles of one material there are, and where the file first names it.
struct MaterialUse {
  std::string first_pointer;
  std::string second_pointer;  // where a second body or particle of it appears; empty if none
  std::size_t order = 0;       // position of first_pointer among all uses
};

std::string interaction_hint(const std::string& a, const std::string& b) {
  return "add {\"materials\": [\"" + a + "\", \"" + b + "\"], \"friction\": ..., \"restitution\": ...} to /interactions";
}

// Every pair of materials that can touch needs an interaction: two moving materials, a moving
// material with itself when two or more bodies or particles have it, a moving material and a
// wall material.
void check_interactions_complete(const SceneSpec& scene, const ScenePointers& pointers, IssueList& issues) {
  std::map<std::string, MaterialUse> moving;
  const auto add_moving = [&](const std::string& name, const std::string& pointer, bool many) {
    const Material* material = scene.find_material(name);
    if (!material || material->rigid) return;  // already reported
    auto [use, inserted] = moving.try_emplace(name, MaterialUse{pointer, "", moving.size()});
    if (!inserted && use->second.second_pointer.empty()) use->second.second_pointer = pointer;
    if (many && use->second.second_pointer.empty()) use->second.second_pointer = pointer;
  };
  for (std::size_t i = 0; i < scene.bodies.size(); ++i)
    add_moving(scene.bodies[i].material, child_pointer(child_pointer("/bodies", i), "material"), false);
  for (std::size_t i = 0; i < scene.particles.size(); ++i) {
    const ParticlePopulation& population = scene.particles[i];
    const bool many = population.total_mass || population.count.value_or(0) >= 2;  // total_mass counts as many
    add_moving(population.material, child_pointer(pointers.populations[i], "material"), many);
  }
  std::vector<std::pair<std::string, std::string>> walls;  // material, pointer
  for (std::size_t i = 0; i < scene.walls.size(); ++i)
    walls.emplace_back(scene.walls[i].material, child_pointer(child_pointer("/walls", i), "material"));
  if (scene.shear_box) {
    walls.emplace_back(scene.shear_box->side_wall_material, "/shear_box/side_wall_material");
    walls.emplace_back(scene.shear_box->cover_material, "/shear_box/cover_material");
  }

  for (const auto& [name, use] : moving) {
    if (!use.second_pointer.empty() && !scene.find_interaction(name, name))
      issues.add(use.second_pointer, "no interaction of material \"" + name +
                                         "\" with itself, and two or more bodies or particles have it; " +
                                         interaction_hint(name, name));
    for (const auto& [other_name, other_use] : moving) {
      if (other_use.order >= use.order || scene.find_interaction(name, other_name)) continue;
      issues.add(use.first_pointer, "no interaction between materials \"" + other_name + "\" and \"" + name +
                                        "\", which can touch (see " + other_use.first_pointer + "); " +
                                        interaction_hint(other_name, name));
    }
  }
  std::vector<std::pair<std::string, std::string>> reported;  // (wall material, moving material)
  for (const auto& [wall_material, wall_pointer] : walls) {
    if (!scene.find_material(wall_material)) continue;  // already reported
    for (const auto& [name, use] : moving) {
      const std::pair<std::string, std::string> pair{wall_material, name};
      if (scene.find_interaction(wall_material, name) ||
          std::find(reported.begin(), reported.end(), pair) != reported.end())
        continue;
      reported.push_back(pair);
      issues.add(wall_pointer, "no interaction between wall material \"" + wall_material + "\" and material \"" +
                                   name + "\" of " + use.first_pointer + ", which can touch; " +
                                   interaction_hint(wall_material, name));
    }
  }
}

// The diameters of a population's clumps lie in [low, high] * mean.
std::pair<double, double> diameter_factor_range(const SizeDistribution& size) {
  if (size.distribution == SizeDistributionKind::constant) return {1.0, 1.0};
  return {size.min_factor, size.max_factor};
}

// E[D^3] / mean^3: for D uniform in [a, b] * mean, (b^4 - a^4) / (4 (b - a)).
double mean_cubed_diameter_factor(const SizeDistribution& size) {
  const auto [low, high] = diameter_factor_range(size);
  if (high == low) return low * low * low;
  return (high * high * high * high - low * low * low * low) / (4.0 * (high - low));
}

// Template spheres of a population in units of D; "sphere" is one sphere of diameter 1.
std::vector<TemplateSphere> population_spheres(const SceneSpec& scene, const ParticlePopulation& population) {
  if (population.template_name == kSphereTemplate) return {TemplateSphere{}};
  const ClumpTemplate* clump_template = scene.find_template(population.template_name);
  return clump_template ? clump_template->spheres : std::vector<TemplateSphere>{};
}

// Estimated solid volume of a population, m^3; 0 when its inputs are invalid (already reported).
// The sum of sphere volumes overestimates a clump of overlapping spheres: a safe bound here.
double estimated_solid_volume(const SceneSpec& scene, const ParticlePopulation& population) {
  if (population.total_mass) {
    const Material* material = scene.find_material(population.material);
    return material && material->density > 0.0 ? *population.total_mass / material->density : 0.0;
  }
  if (!population.count) return 0.0;
  double template_volume = 0.0;  // units of D^3
  for (const auto& sphere : population_spheres(scene, population))
    template_volume += std::numbers::pi / 6.0 * sphere.diameter * sphere.diameter * sphere.diameter;
  const double mean = population.diameter.mean;
  return static_cast<double>(*population.count) * template_volume * mean * mean * mean *
         mean_cubed_diameter_factor(population.diameter);
}

// Derived values in messages: six significant digits.
std::string format_estimate(double value) { return fmt::format("{:.6g}", value); }

void check_fill(double solid_volume, double container_volume, const std::string& container,
                const std::string& pointer, IssueList& issues) {
  if (container_volume <= 0.0 || solid_volume <= kMaxSolidFraction * container_volume) return;
  issues.add(pointer, "the particles' estimated solid volume " + format_estimate(solid_volume) + " m^3 is " +
                          format_estimate(solid_volume / container_volume) + " of the " + container + " volume " +
                          format_estimate(container_volume) + " m^3, more than " + format_number(kMaxSolidFraction) +
                          "; give fewer particles or a larger " + container);
}

// Sizes the similarity scale (and growth's initial size) make too small or too large for a
// double and the neighbour grids: scale.alpha = 5e-324 makes every length 0, and a grid of cells
// of zero size never ends. Below a nanometre a grain is not a DEM grain.
void check_scaled_sizes(const SceneSpec& scene, double smallest_sphere, double box_length, IssueList& issues) {
  constexpr double kSmallestSphere = 1e-9;  // m, after scaling, at insertion
  constexpr double kLargestBox = 1e6;       // m, after scaling
  const double alpha = scene.scale.alpha;
  const bool grows = scene.protocol.packing == PackingMethod::growth;
  const double insertion = grows ? scene.protocol.growth.initial_size_factor : 1.0;
  const std::string pointer = alpha != 1.0 ? "/scale/alpha"
                              : grows      ? "/protocol/growth/initial_size_factor"
                                           : "/particles";
  if (smallest_sphere > 0.0 && !(smallest_sphere * alpha * insertion >= kSmallestSphere))
    issues.add(pointer, fmt::format("makes the smallest sphere {:.3g} m at insertion (diameter {:.3g} m x alpha {:.3g}"
                                    " x initial size {:.3g}), below {:g} m: no grain, and no neighbour grid, is "
                                    "that small",
                                    smallest_sphere * alpha * insertion, smallest_sphere, alpha, insertion,
                                    kSmallestSphere));
  if (!(box_length * alpha <= kLargestBox))
    issues.add("/scale/alpha", fmt::format("makes the box {:.3g} m long, more than {:g} m", box_length * alpha,
                                           kLargestBox));
}

void check_box(const SceneSpec& scene, const ScenePointers& pointers, IssueList& issues) {
  const bool direct_shear = scene.protocol.type == ProtocolType::direct_shear;
  if (direct_shear && scene.shear_box) {
    const ShearBox& box = *scene.shear_box;
    double smallest_sphere = 0.0;  // m; 0 = no valid population
    double solid_volume = 0.0;
    for (const auto& population : scene.particles) {
      const auto spheres = population_spheres(scene, population);
      if (spheres.empty() || population.diameter.mean <= 0.0) continue;
      double smallest = spheres.front().diameter;
      for (const auto& sphere : spheres) smallest = std::min(smallest, sphere.diameter);
      smallest *= diameter_factor_range(population.diameter).first * population.diameter.mean;
      smallest_sphere = smallest_sphere == 0.0 ? smallest : std::min(smallest_sphere, smallest);
      solid_volume += estimated_solid_volume(scene, population);
    }
    if (smallest_sphere > 0.0 && box.gap >= smallest_sphere)
      issues.add("/shear_box/gap", "must be smaller than the smallest sphere diameter of the particles, " +
                                       format_estimate(smallest_sphere) + " m (got " + format_number(box.gap) + ")");
    // Past the box's length the halves no longer face each other: the run would end in a failure.
    if (scene.protocol.shear_displacement >= box.length)
      issues.add("/protocol/shear_displacement", "must be shorter than the box, /shear_box/length " +
                                                     format_number(box.length) + " m (got " +
                                                     format_number(scene.protocol.shear_displacement) + ")");
    check_scaled_sizes(scene, smallest_sphere, box.length, issues);
    const double box_volume = box.length * box.width * (box.upper_height + box.lower_height + box.gap);
    check_fill(solid_volume, box_volume, "shear box", "/particles", issues);
    return;
  }
  for (std::size_t i = 0; i < scene.particles.size(); ++i) {
    const ParticlePopulation& population = scene.particles[i];
    if (!population.insertion_region) continue;
    const auto& [low, high] = *population.insertion_region;
    const double region_volume = (high[0] - low[0]) * (high[1] - low[1]) * (high[2] - low[2]);
    check_fill(estimated_solid_volume(scene, population), region_volume, "insertion region",
               pointers.populations[i], issues);
  }
}

}  // namespace

void validate_scene(const SceneSpec& scene, const ScenePointers& pointers, IssueList& issues) {
  check_references(scene, pointers, issues);
  check_protocol_needs(scene, pointers, issues);
  check_interactions_complete(scene, pointers, issues);
  check_box(scene, pointers, issues);
}

}  // namespace shearbox::scene
