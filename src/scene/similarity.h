// The paper's similarity rules (NOTES.md, Sec. III): with every length multiplied by alpha and
// gravity and density unchanged, time scales as alpha^(1/2) and mass as alpha^3.
#pragma once

#include <functional>

#include "scene/scene_spec.h"

namespace shearbox::scene {

enum class Dimension { length, time, velocity, angular_velocity, mass, force, stress, stiffness };

// The factor a quantity of `dimension` is multiplied by at scale `alpha`. The time factor is
// std::sqrt(alpha), so alpha = 4 gives exactly 2 (and every factor of a power of 4 is exact).
double similarity_factor(Dimension dimension, double alpha);

// Calls `visit` on every dimensional field of the scene, with its dimension: the one table of
// which field scales how. Dimensionless fields and density and gravity are not visited.
void for_each_dimensional_field(SceneSpec& scene, const std::function<void(double&, Dimension)>& visit);

// Multiplies every dimensional field by its factor at scene.scale.alpha, then sets alpha to 1.
void apply_similarity_scale(SceneSpec& scene);

}  // namespace shearbox::scene
