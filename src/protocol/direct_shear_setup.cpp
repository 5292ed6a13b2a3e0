#include "protocol/direct_shear_setup.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "protocol/particle_memory.h"
#include "scene/scene_parser.h"

namespace shearbox::protocol {

namespace {

// The particles' size at insertion, as a fraction of their full size: growth starts them small,
// a pour at full size.
double insertion_size_factor(const scene::Protocol& protocol) {
  return protocol.packing == scene::PackingMethod::pour ? 1.0 : protocol.growth.initial_size_factor;
}

}  // namespace

DirectShearWorld build_direct_shear_world(const scene::SceneSpec& scene, const scene::PackingState* state) {
  DirectShearWorld result;
  result.built = build_world(scene);
  result.state = state;
  const scene::ShearBox& box = *scene.shear_box;
  // Flanges as wide as the shear displacement plus two of the largest particles.
  double largest_diameter = 0.0;
  for (const auto& population : scene.particles)
    largest_diameter = std::max(largest_diameter, population.diameter.mean * population.diameter.max_factor);
  const double top = fill_top(box, scene.protocol);
  result.walls = add_shear_box_walls(box, material_index(scene, box.side_wall_material),
                                     material_index(scene, box.cover_material),
                                     scene.protocol.shear_displacement + 2.0 * largest_diameter, top,
                                     result.built);
  if (state) {
    add_bodies(scene, state->bodies, result.built);
    return result;
  }
  check_particle_memory(scene);
  // The closed box (growth), or the pour column over its footprint.
  const std::array<Eigen::Vector3d, 2> fill_region{
      Eigen::Vector3d(-0.5 * box.length, -0.5 * box.width, shear_box_levels(box).bottom),
      Eigen::Vector3d(0.5 * box.length, 0.5 * box.width, top)};
  clump::Random random(scene.seed);
  try {
    for (std::size_t p = 0; p < scene.particles.size(); ++p)
      insert_population(scene, p, fill_region, insertion_size_factor(scene.protocol), random, result.built);
  } catch (const std::invalid_argument& error) {
    if (scene.protocol.packing != scene::PackingMethod::pour) throw;
    // Name the key that enlarges the region: inserting full-size clumps at random into the
    // column of a narrow box can fail.
    throw std::invalid_argument(
        fmt::format("{} (the region is the pour column: raise /protocol/pour/height_factor, now {:g})", error.what(),
                    scene.protocol.pour.height_factor));
  }
  return result;
}

DirectShearOptions prepare_engine(Engine& engine, const DirectShearWorld& world, const scene::SceneSpec& scene) {
  DirectShearOptions options;
  if (!world.state) {
    engine.set_size_scale(insertion_size_factor(scene.protocol));
    return options;
  }
  // The same engine continues from its own state (plate and walls included); another one starts
  // from the bodies and the plate's height alone, and first settles them under the load.
  if (world.state->engine && world.state->engine->engine == engine.backend_name()) {
    engine.restore_state(*world.state->engine);
  } else {
    engine.move_wall(world.walls.plate, Eigen::Vector3d(0.0, 0.0, world.state->plate_z));
    options.reequilibrate = true;
  }
  options.from_state = true;
  options.plate_velocity = world.state->plate_velocity;
  return options;
}

scene::PackingState packing_state(const Engine& engine, const DirectShearWorld& world, const scene::SceneSpec& scene,
                                  double plate_velocity) {
  scene::PackingState state;
  state.scene_hash = scene::scene_hash(scene);
  state.packing_identity = scene::packing_identity(scene);
  state.bodies = scene_bodies(engine, world.built);
  state.plate_z = engine.wall_point(world.walls.plate).z();
  state.plate_velocity = plate_velocity;
  state.engine = engine.save_state();
  return state;
}

}  // namespace shearbox::protocol
