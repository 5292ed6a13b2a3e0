#include "scene/similarity.h"

#include <cmath>

namespace shearbox::scene {

double similarity_factor(Dimension dimension, double alpha) {
  const double time = std::sqrt(alpha);
  switch (dimension) {
    case Dimension::length: return alpha;
    case Dimension::time: return time;
    case Dimension::velocity: return time;  // length / time = alpha / alpha^(1/2)
    case Dimension::angular_velocity: return 1.0 / time;
    case Dimension::mass:
    case Dimension::force: return alpha * alpha * alpha;  // mass ~ alpha^3; force = mass g
    case Dimension::stress: return alpha;                 // force / area = alpha^3 / alpha^2
    case Dimension::stiffness: return alpha * alpha;      // force / length = alpha^3 / alpha
  }
  return 1.0;
}

namespace {

void visit_vec3(Vec3& vector, Dimension dimension, const std::function<void(double&, Dimension)>& visit) {
  for (double& component : vector) visit(component, dimension);
}

void visit_direct_shear_fields(Protocol& protocol, const std::function<void(double&, Dimension)>& visit) {
  visit(protocol.normal_load, Dimension::force);
  visit(protocol.shear_velocity, Dimension::velocity);
  visit(protocol.shear_displacement, Dimension::length);
  for (double& end : protocol.average_window) visit(end, Dimension::length);
  visit(protocol.growth.duration, Dimension::time);
  visit(protocol.growth.settle_time, Dimension::time);
  // With packing growth the pour block is neither read nor printed: it keeps its defaults.
  if (protocol.packing == PackingMethod::pour) visit(protocol.pour.duration, Dimension::time);
  visit(protocol.loading.ramp_duration, Dimension::time);
  visit(protocol.loading.min_duration, Dimension::time);
  visit(protocol.loading.max_duration, Dimension::time);
  // k (z_plate - z0) is a force: k ~ alpha^3 / alpha, so k D / P stays constant.
  visit(protocol.normal_stiffness, Dimension::stiffness);
}

}  // namespace

void for_each_dimensional_field(SceneSpec& scene, const std::function<void(double&, Dimension)>& visit) {
  for (auto& material : scene.materials) visit(material.youngs_modulus, Dimension::stress);
  for (auto& body : scene.bodies) {
    visit(body.radius, Dimension::length);
    visit(body.diameter, Dimension::length);
    visit_vec3(body.position, Dimension::length, visit);
    visit_vec3(body.velocity, Dimension::velocity, visit);
    visit_vec3(body.angular_velocity, Dimension::angular_velocity, visit);
  }
  for (auto& wall : scene.walls) {
    visit_vec3(wall.point, Dimension::length, visit);
    visit_vec3(wall.velocity, Dimension::velocity, visit);
  }
  for (auto& population : scene.particles) {
    visit(population.diameter.mean, Dimension::length);
    if (population.total_mass) visit(*population.total_mass, Dimension::mass);
    if (population.insertion_region)
      for (auto& corner : *population.insertion_region) visit_vec3(corner, Dimension::length, visit);
  }
  if (scene.shear_box) {
    ShearBox& box = *scene.shear_box;
    for (double* length : {&box.length, &box.width, &box.upper_height, &box.lower_height, &box.gap})
      visit(*length, Dimension::length);
    visit(box.plate_mass, Dimension::mass);
  }
  // Only the fields of the protocol's type: the others keep their defaults, as printed.
  Protocol& protocol = scene.protocol;
  if (protocol.type == ProtocolType::free) visit(protocol.duration, Dimension::time);
  if (protocol.type == ProtocolType::direct_shear) visit_direct_shear_fields(protocol, visit);
  if (scene.numerics.dem.time_step) visit(*scene.numerics.dem.time_step, Dimension::time);
  // Always (its default too): the file describes the scene at alpha = 1.
  visit(scene.numerics.bullet.time_step, Dimension::time);
  visit(scene.output.interval, Dimension::time);
}

void apply_similarity_scale(SceneSpec& scene) {
  const double alpha = scene.scale.alpha;
  for_each_dimensional_field(scene, [alpha](double& value, Dimension dimension) {
    value *= similarity_factor(dimension, alpha);
  });
  scene.scale.alpha = 1.0;
}

}  // namespace shearbox::scene
