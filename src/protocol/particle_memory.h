// The memory a run's particles will need, estimated from the scene before any particle exists.
// Scene validation refuses particles that do not fit their box; this refuses, at once, particles
// that fit a (huge) box but not the machine: a count of 1e12 in a box of 1e5 m would otherwise
// fill the memory during insertion before anything fails.
//
// 1.5 KiB a sphere bounds the DEM engine's per-sphere, per-body and per-contact arrays with room:
// the peak resident set of a dense bed of 2e5 spheres is 1216 bytes a sphere, of 1e6 spheres 1189,
// a dilute one of 2e5 665 (results/bench/memory_2026-12-16.md).
#pragma once

#include "scene/scene_spec.h"

namespace shearbox::protocol {

inline constexpr double kBytesPerSphere = 1536.0;

// Bytes of one cell of the grid that insertion buckets the placed spheres on (world_builder.cpp:
// a std::vector per cell, cells about a particle wide at the insertion size, so a tiny
// growth.initial_size_factor makes many).
inline constexpr double kBytesPerInsertionCell = 24.0;

struct ParticleMemoryEstimate {
  double particles = 0.0;  // count, or for a population given by mass at least total_mass / largest particle mass
  double spheres = 0.0;
  double insertion_cells = 0.0;  // at most, over the populations (each is inserted with its own grid)
  double bytes = 0.0;      // spheres x kBytesPerSphere + insertion_cells x kBytesPerInsertionCell
};

ParticleMemoryEstimate estimate_particle_memory(const scene::SceneSpec& scene);

// The machine's physical memory, bytes.
double physical_memory_bytes();

// Throws SceneError at /particles, stating the estimate, when it exceeds `available_bytes`.
void check_particle_memory(const scene::SceneSpec& scene, double available_bytes = physical_memory_bytes());

}  // namespace shearbox::protocol
