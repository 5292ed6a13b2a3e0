#include "protocol/direct_shear_setup.h"

#include <algorithm>

#include "protocol/particle_memory.h"
#include "scene/scene_parser.h"

namespace shearbox::protocol {

DirectShearWorld build_direct_shear_world(const scene::SceneSpec& scene, const scene::PackingState* state) {
  DirectShearWorld result;
  result.built = build_world(scene);
  result.state = state;
  const scene::ShearBox& box = *scene.shear_box;
  // Flanges as wide as the shear displacement plus two of the largest particles.
  double largest_diameter = 0.0;
  for (const auto& population : scene.particles)
    largest_diameter = std::max(largest_diameter, population.diameter.mean * population.diameter.max_factor);
  result.walls = add_shear_box_walls(box, material_index(scene, box.side_wall_material),
                                     material_index(scene, box.cover_material),
                                     scene.protocol.shear_displacement + 2.0 * largest_diameter, result.built.world);
  if (state) {
    add_bodies(scene, state->bodies, result.built);
    return result;
  }
  check_particle_memory(scene);
  const ShearBoxLevels levels = shear_box_levels(box);
  const std::array<Eigen::Vector3d, 2> interior{Eigen::Vector3d(-0.5 * box.length, -0.5 * box.width, levels.bottom),
                                                Eigen::Vector3d(0.5 * box.length, 0.5 * box.width, levels.plate_start)};
  clump::Random random(scene.seed);
  for (std::size_t p = 0; p < scene.particles.size(); ++p)
    insert_population(scene, p, interior, scene.protocol.growth.initial_size_factor, random, result.built);
  return result;
}

DirectShearOptions prepare_engine(Engine& engine, const DirectShearWorld& world, const scene::SceneSpec& scene) {
  DirectShearOptions options;
  if (!world.state) {
    engine.set_size_scale(scene.protocol.growth.initial_size_factor);
    return options;
  }
  engine.move_wall(world.walls.plate, Eigen::Vector3d(0.0, 0.0, world.state->plate_z));
  // The same engine continues exactly; another one starts from the bodies alone and first
  // settles them under the load.
  if (world.state->engine && world.state->engine->backend == engine.backend_name())
    engine.restore_exact_state(*world.state->engine);
  else
    options.reequilibrate = true;
  options.from_state = true;
  options.plate_velocity = world.state->plate_velocity;
  return options;
}

scene::PackingState packing_state(const Engine& engine, const DirectShearWorld& world, const scene::SceneSpec& scene,
                                  double plate_velocity) {
  scene::PackingState state;
  state.scene_hash = scene::scene_hash(scene);
  state.bodies = scene_bodies(engine, world.built);
  state.plate_z = engine.wall_point(world.walls.plate).z();
  state.plate_velocity = plate_velocity;
  state.engine = engine.exact_state();
  return state;
}

}  // namespace shearbox::protocol
