#include "protocol/world_builder.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace shearbox::protocol {
namespace {

Eigen::Vector3d to_eigen(const scene::Vec3& v) { return {v[0], v[1], v[2]}; }

// Shoemake's uniform random rotation from three uniform numbers.
Eigen::Quaterniond random_orientation(clump::Random& random) {
  const double u1 = random.uniform01();
  const double u2 = 2.0 * std::numbers::pi * random.uniform01();
  const double u3 = 2.0 * std::numbers::pi * random.uniform01();
  const double a = std::sqrt(1.0 - u1);
  const double b = std::sqrt(u1);
  return Eigen::Quaterniond(b * std::cos(u3), a * std::sin(u2), a * std::cos(u2), b * std::sin(u3)).normalized();
}

// Spheres already placed, bucketed on a uniform grid for the overlap test of insertion.
class PlacedSpheres {
 public:
  PlacedSpheres(const std::array<Eigen::Vector3d, 2>& region, double cell_size)
      : origin_(region[0]), cell_size_(cell_size) {
    for (int axis = 0; axis < 3; ++axis)
      dims_[axis] = std::max<std::int64_t>(
          1, static_cast<std::int64_t>(std::ceil((region[1][axis] - region[0][axis]) / cell_size)));
    // Insertion is set-up, not the hot loop: a vector of small vectors is clear and fast enough.
    cells_.resize(static_cast<std::size_t>(dims_[0] * dims_[1] * dims_[2]));
  }

  bool overlaps(const Eigen::Vector3d& centre, double radius) const {
    std::int64_t c[3];
    for (int axis = 0; axis < 3; ++axis) c[axis] = coordinate(centre, axis);
    for (std::int64_t z = std::max<std::int64_t>(c[2] - 1, 0); z <= std::min(c[2] + 1, dims_[2] - 1); ++z)
      for (std::int64_t y = std::max<std::int64_t>(c[1] - 1, 0); y <= std::min(c[1] + 1, dims_[1] - 1); ++y)
        for (std::int64_t x = std::max<std::int64_t>(c[0] - 1, 0); x <= std::min(c[0] + 1, dims_[0] - 1); ++x)
          for (const std::size_t k : cells_[static_cast<std::size_t>((z * dims_[1] + y) * dims_[0] + x)]) {
            const double reach = radius + radii_[k];
            if ((centres_[k] - centre).squaredNorm() < reach * reach) return true;
          }
    return false;
  }

  void add(const Eigen::Vector3d& centre, double radius) {
    std::int64_t c[3];
    for (int axis = 0; axis < 3; ++axis) c[axis] = coordinate(centre, axis);
    cells_[static_cast<std::size_t>((c[2] * dims_[1] + c[1]) * dims_[0] + c[0])].push_back(centres_.size());
    centres_.push_back(centre);
    radii_.push_back(radius);
  }

 private:
  std::int64_t coordinate(const Eigen::Vector3d& x, int axis) const {
    const auto c = static_cast<std::int64_t>(std::floor((x[axis] - origin_[axis]) / cell_size_));
    return std::clamp<std::int64_t>(c, 0, dims_[axis] - 1);
  }

  Eigen::Vector3d origin_;
  double cell_size_;
  std::int64_t dims_[3] = {1, 1, 1};
  std::vector<std::vector<std::size_t>> cells_;
  std::vector<Eigen::Vector3d> centres_;
  std::vector<double> radii_;
};

}  // namespace

int material_index(const scene::SceneSpec& scene, const std::string& name) {
  for (std::size_t m = 0; m < scene.materials.size(); ++m)
    if (scene.materials[m].name == name) return static_cast<int>(m);
  throw std::invalid_argument("unknown material '" + name + "'");
}

TemplatePose template_pose(const BodyDefinition& body, const Eigen::Vector3d& centre_of_mass,
                           const Eigen::Quaterniond& body_orientation) {
  const Eigen::Quaterniond orientation = (body_orientation * body.shape->body_from_template).normalized();
  return {centre_of_mass - orientation * (body.shape->centre_of_mass_in_template * body.scale), orientation};
}

BodyFactory::BodyFactory(const scene::SceneSpec& scene) {
  const auto& numerics = scene.numerics.dem;
  auto add = [&](const std::string& name, const scene::ClumpTemplate& clump_template) {
    double smallest_diameter = clump_template.spheres.front().diameter;
    for (const auto& sphere : clump_template.spheres) smallest_diameter = std::min(smallest_diameter, sphere.diameter);
    const bool single_sphere = clump_template.spheres.size() == 1;
    UnitShape unit;
    unit.shape = clump::make_clump_shape(
        clump_template, 1.0, 1.0, single_sphere ? scene::MassPropertiesMethod::exact : numerics.mass_properties,
        smallest_diameter / numerics.voxel_resolution);
    for (const auto& sphere : clump_template.spheres)
      unit.bounding_radius = std::max(unit.bounding_radius, to_eigen(sphere.centre).norm() + 0.5 * sphere.diameter);
    auto spheres = std::make_shared<ShapeDefinition>();
    spheres->sphere_offsets = unit.shape.body_offsets;
    spheres->sphere_radii = unit.shape.radii;
    spheres->template_name = name;
    spheres->body_from_template = unit.shape.template_from_body.conjugate();
    spheres->centre_of_mass_in_template = unit.shape.mass_properties.centre_of_mass;
    unit.spheres = std::move(spheres);
    shapes_.emplace_back(name, std::move(unit));
  };
  scene::ClumpTemplate sphere;
  sphere.name = "sphere";
  sphere.spheres = {scene::TemplateSphere{{0.0, 0.0, 0.0}, 1.0}};
  add("sphere", sphere);
  for (const auto& clump_template : scene.clump_templates) add(clump_template.name, clump_template);
}

const BodyFactory::UnitShape& BodyFactory::unit_shape(const std::string& template_name) const {
  for (const auto& [name, shape] : shapes_)
    if (name == template_name) return shape;
  throw std::invalid_argument("unknown clump template '" + template_name + "'");
}

double BodyFactory::unit_bounding_radius(const std::string& template_name) const {
  return unit_shape(template_name).bounding_radius;
}

double BodyFactory::unit_volume(const std::string& template_name) const {
  return unit_shape(template_name).shape.mass_properties.volume;
}

BodyDefinition BodyFactory::make(const std::string& template_name, double diameter, int material, double density,
                                 const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation) const {
  const UnitShape& unit_template = unit_shape(template_name);
  const clump::ClumpShape& unit = unit_template.shape;
  BodyDefinition body;
  body.shape = unit_template.spheres;
  body.scale = diameter;  // similarity: lengths ~ D
  body.material = material;
  // Similarity: mass ~ D^3, inertia ~ D^5 at a fixed density.
  const double volume_factor = density * diameter * diameter * diameter;
  body.mass = unit.mass_properties.mass * volume_factor;
  body.principal_moments = unit.mass_properties.principal_moments * (volume_factor * diameter * diameter);
  body.position = position + orientation * (unit.mass_properties.centre_of_mass * diameter);
  body.orientation = (orientation * unit.template_from_body).normalized();
  return body;
}

void add_bodies(const scene::SceneSpec& scene, const std::vector<scene::Body>& bodies, WorldDefinition& world) {
  const BodyFactory factory(scene);
  for (const auto& b : bodies) {
    const int material = material_index(scene, b.material);
    const double density = scene.materials[static_cast<std::size_t>(material)].density;
    const bool sphere = b.shape == scene::BodyShape::sphere;
    const Eigen::Quaterniond orientation(b.orientation[0], b.orientation[1], b.orientation[2], b.orientation[3]);
    BodyDefinition body = factory.make(sphere ? "sphere" : b.template_name, sphere ? 2.0 * b.radius : b.diameter,
                                       material, density, to_eigen(b.position), orientation);
    body.velocity = to_eigen(b.velocity);
    body.angular_velocity = to_eigen(b.angular_velocity);
    world.bodies.push_back(std::move(body));
  }
}

std::vector<scene::Body> scene_bodies(const Engine& engine, const WorldDefinition& world) {
  const BodyStateView view = engine.bodies();
  std::vector<scene::Body> bodies;
  for (std::size_t b = 0; b < view.position.size(); ++b) {
    const BodyDefinition& definition = world.bodies[b];
    const TemplatePose pose = template_pose(definition, view.position[b], view.orientation[b]);
    scene::Body body;
    const std::string& template_name = definition.shape->template_name;
    const bool sphere = template_name == "sphere";
    body.shape = sphere ? scene::BodyShape::sphere : scene::BodyShape::clump;
    body.template_name = sphere ? "" : template_name;
    body.radius = sphere ? 0.5 * definition.scale : 0.0;
    body.diameter = sphere ? 0.0 : definition.scale;
    body.material = world.materials[static_cast<std::size_t>(world.bodies[b].material)].name;
    body.position = {pose.position.x(), pose.position.y(), pose.position.z()};
    body.orientation = sphere ? scene::Quat{1.0, 0.0, 0.0, 0.0}
                              : scene::Quat{pose.orientation.w(), pose.orientation.x(), pose.orientation.y(),
                                            pose.orientation.z()};
    body.velocity = {view.velocity[b].x(), view.velocity[b].y(), view.velocity[b].z()};
    body.angular_velocity = {view.angular_velocity[b].x(), view.angular_velocity[b].y(), view.angular_velocity[b].z()};
    bodies.push_back(body);
  }
  return bodies;
}

WorldDefinition build_world(const scene::SceneSpec& scene) {
  WorldDefinition world;
  world.gravity = to_eigen(scene.gravity);
  for (const auto& m : scene.materials)
    world.materials.push_back({m.name, m.rigid, m.density, m.youngs_modulus, m.poisson_ratio});
  for (const auto& i : scene.interactions)
    world.interactions.push_back(
        {material_index(scene, i.material_a), material_index(scene, i.material_b), i.friction, i.restitution});

  add_bodies(scene, scene.bodies, world);
  for (const auto& w : scene.walls) {
    WallDefinition wall;
    wall.name = w.name;
    wall.shape = WallShape::plane;
    wall.material = material_index(scene, w.material);
    wall.point = to_eigen(w.point);
    wall.normal = to_eigen(w.normal).normalized();
    wall.velocity = to_eigen(w.velocity);
    world.walls.push_back(wall);
  }
  return world;
}

void insert_population(const scene::SceneSpec& scene, std::size_t population_index,
                       const std::array<Eigen::Vector3d, 2>& region, double size_factor, clump::Random& random,
                       WorldDefinition& world) {
  const BodyFactory factory(scene);
  const auto& population = scene.particles[population_index];
  const int material = material_index(scene, population.material);
  const double density = scene.materials[static_cast<std::size_t>(material)].density;
  const double unit_mass = factory.unit_volume(population.template_name) * density;
  const double unit_reach = factory.unit_bounding_radius(population.template_name);
  std::vector<double> diameters;
  double mass = 0.0;
  for (std::int64_t n = 0;; ++n) {
    if (population.count && n >= *population.count) break;
    if (population.total_mass && mass >= *population.total_mass) break;
    diameters.push_back(clump::draw_diameter(population.diameter, random));
    mass += unit_mass * diameters.back() * diameters.back() * diameters.back();
  }
  if (diameters.empty()) return;
  const double largest_diameter = *std::max_element(diameters.begin(), diameters.end());

  PlacedSpheres placed(region, 2.0 * unit_reach * largest_diameter * size_factor);
  for (const auto& body : world.bodies)
    for (std::size_t s = 0; s < body.sphere_count(); ++s)
      placed.add(body.position + body.orientation * body.sphere_offset(s), body.sphere_radius(s));

  // The body is defined at full size; it is placed as it will be at size_factor, its spheres
  // drawn towards its centre of mass (the engine's set_size_scale does the same).
  constexpr int kAttemptsPerParticle = 2000;
  std::vector<Eigen::Vector3d> centres;
  for (std::size_t n = 0; n < diameters.size(); ++n) {
    bool inserted = false;
    for (int attempt = 0; attempt < kAttemptsPerParticle && !inserted; ++attempt) {
      const Eigen::Quaterniond orientation = random_orientation(random);
      BodyDefinition body = factory.make(population.template_name, diameters[n], material, density,
                                         Eigen::Vector3d::Zero(), orientation);
      double reach = 0.0;
      for (std::size_t s = 0; s < body.sphere_count(); ++s)
        reach = std::max(reach, size_factor * (body.sphere_offset(s).norm() + body.sphere_radius(s)));
      for (int axis = 0; axis < 3; ++axis)
        body.position[axis] = random.uniform(region[0][axis] + reach, region[1][axis] - reach);
      centres.clear();
      bool free = true;
      for (std::size_t s = 0; s < body.sphere_count() && free; ++s) {
        centres.push_back(body.position + size_factor * (body.orientation * body.sphere_offset(s)));
        free = !placed.overlaps(centres.back(), size_factor * body.sphere_radius(s));
      }
      if (!free) continue;
      for (std::size_t s = 0; s < body.sphere_count(); ++s) placed.add(centres[s], size_factor * body.sphere_radius(s));
      world.bodies.push_back(std::move(body));
      inserted = true;
    }
    if (!inserted)
      throw std::invalid_argument("/particles/" + std::to_string(population_index) + ": random insertion placed only " +
                                  std::to_string(n) + " of " + std::to_string(diameters.size()) + " particles (" +
                                  std::to_string(kAttemptsPerParticle) +
                                  " attempts for the next one); enlarge the region or insert fewer particles");
  }
}

}  // namespace shearbox::protocol
