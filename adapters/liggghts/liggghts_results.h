// LIGGGHTS's record files and log -> shearbox's series.csv, walls.csv and summary.json, with the
// protocol's definitions (direct_shear.h, Eq. 14): F_N = P + W_P + W_M, F_S the x-forces of the
// particles on the upper box, mu_b = F_S / F_N, x* = s / D, z* = (plate - plate at shear start) / D.
// What LIGGGHTS does not report (overlaps, force chains, the critical step) is absent from the
// summary and an empty cell in series.csv, never a zero.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "liggghts/liggghts_deck.h"
#include "protocol/direct_shear_setup.h"
#include "scene/scene_spec.h"

namespace shearbox::liggghts {

struct LiggghtsRun {
  double time_step = 0.0;    // s
  double wall_time_s = 0.0;  // of the LIGGGHTS process
  int ranks = 1;
};

// Reads the run folder's records and log, writes series.csv and (output.walls) walls.csv, and
// returns the summary. Throws LiggghtsFailure when a record file is missing or malformed.
nlohmann::json convert_liggghts_output(const scene::SceneSpec& scene, const protocol::DirectShearWorld& world,
                                       const LiggghtsDeck& deck, const LiggghtsRun& run,
                                       const std::filesystem::path& directory);

}  // namespace shearbox::liggghts
