// A world's materials and interactions as LIGGGHTS-PUBLIC 3.8 commands, shared by the direct
// shear's deck (liggghts_deck.h) and the elementary cases' decks (liggghts_elementary.h):
// one atom type per material (world order, type = index + 1), a rigid material made very stiff,
// per-type-pair friction and the restitution that gives the DEM's damping (docs/liggghts.md
// "Every other mapping"), and the Hertz-Mindlin pair style with its force clipped at zero.
#pragma once

#include <string>

#include "core/engine.h"

namespace shearbox::liggghts {

// The contact model of walls (fix wall/gran ... <model> <wall style> ... limitForce on), the pair style's.
inline constexpr const char* kWallModel = "model hertz tangential history";

// From `hard_particles yes` to `pair_coeff * *`: the property/global fixes and the pair style.
std::string liggghts_contact_model(const protocol::WorldDefinition& world);

}  // namespace shearbox::liggghts
