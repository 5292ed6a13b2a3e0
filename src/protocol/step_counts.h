// The step counts a direct-shear run will take, checked before its first step: a duration that
// rounds to no step makes its stage silently empty, one beyond what an int64 counts overflows
// (extreme scale.alpha, time_step_fraction, youngs_modulus, shear_velocity), and an output
// interval longer than the whole run writes no row. Each is bad input naming the scene's pointer.
// `run` and `check` both call it once the engine's time step is known.
#pragma once

#include "scene/scene_spec.h"

namespace shearbox::protocol {

// Throws scene::SceneError naming each offending pointer, with the count and the time step (s).
void check_step_counts(const scene::SceneSpec& scene, double time_step);

}  // namespace shearbox::protocol
