// Everything a direct-shear run needs before an engine exists: the scene's world, the box
// (shear_box.h) and the particles, either inserted at random (at the growth stage's initial size
// in the closed box, or at full size in the pour column) or taken from a state file. Shared by
// every command and backend.
#pragma once

#include "protocol/direct_shear.h"
#include "protocol/shear_box.h"
#include "protocol/world_builder.h"
#include "scene/packing_state.h"
#include "scene/scene_spec.h"

namespace shearbox::protocol {

struct DirectShearWorld {
  WorldDefinition built;
  ShearBoxWalls walls;
  const scene::PackingState* state = nullptr;  // the packing it starts from, if any
};

// With `state`, the bodies are the state's (full size); else the scene's particles are inserted
// into the closed box at growth.initial_size_factor (packing "growth"), or at full size into the
// column from the box's bottom to fill_top (packing "pour"), whose top the upper side walls and
// the plate reach (shear_box.h).
DirectShearWorld build_direct_shear_world(const scene::SceneSpec& scene, const scene::PackingState* state);

// Readies an engine made from world.built: the particles' size at insertion; or, from a
// state file, the engine's own state when the same engine wrote it, else the state's plate
// height. Returns the options for run_direct_shear.
DirectShearOptions prepare_engine(Engine& engine, const DirectShearWorld& world, const scene::SceneSpec& scene);

// The packing as a state file holds it, after loading (for --save-state).
scene::PackingState packing_state(const Engine& engine, const DirectShearWorld& world, const scene::SceneSpec& scene,
                                  double plate_velocity);

}  // namespace shearbox::protocol
