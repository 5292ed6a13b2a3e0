// The settled-pour scene of the benchmarks (scenes/pour.json), written once for shearbox_bench
// and shearbox_speed.
#pragma once

#include <array>

#include "protocol/world_builder.h"
#include "scene/scene_spec.h"

namespace shearbox::bench {

inline std::array<Eigen::Vector3d, 2> region_of(const scene::ParticlePopulation& population) {
  const auto& r = *population.insertion_region;
  return {Eigen::Vector3d(r[0][0], r[0][1], r[0][2]), Eigen::Vector3d(r[1][0], r[1][1], r[1][2])};
}

// The pour scene's world with its particles inserted, as the `free` protocol would start it.
inline protocol::WorldDefinition pour_world(const scene::SceneSpec& scene) {
  protocol::WorldDefinition built = protocol::build_world(scene);
  clump::Random random(scene.seed);
  protocol::insert_population(scene, 0, region_of(scene.particles[0]), 1.0, random, built);
  return built;
}

}  // namespace shearbox::bench
