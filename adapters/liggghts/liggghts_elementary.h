// The elementary cases (protocol/elementary_cases.h: drop, oblique impact, incline, column) on
// LIGGGHTS, from the same set-ups (protocol::elementary_cases) as the in-process engines and
// scored by the same protocol::set_measured, so the closed forms and tolerances are written once.
//
// Each case's world becomes a small deck, `DIR/NN-<case>/in.case`, run as a separate process:
//   single spheres   create_atoms single + set diameter, density (the body's mass), velocity; fix nve/sphere
//   one clump        fix particletemplate/multisphere (spheres about the centre of mass in world axes, the
//                    exact mass and inertia tensor), inserted once at its centre (fix insert/pack,
//                    orientation template), fix multisphere
//   planes           one primitive fix wall/gran each (x/y/zplane: axis-aligned planes only), the floor
//                    storing its force on the spheres (store_force) for the column's pressure
//   materials        those of the direct shear's deck (liggghts_materials.h): Hertz-Mindlin with
//                    limitForce on, the restitution mapped to the DEM's damping, walls very stiff
//   time step        the DEM's for that world (core::chosen_time_step of its critical step, the
//                    scene's numerics); neighbour skin the scene's neighbour_skin x the smallest radius
// The deck runs the case's schedule (a bounce for its whole time limit: without gravity the sphere
// flies on once it has left the floor; an incline's settling and window; the column in chunks
// until quiet) and prints `shearbox-observe ...` lines, read back from its log.
#pragma once

#include <filesystem>
#include <vector>

#include "liggghts/liggghts_process.h"
#include "protocol/elementary_cases.h"
#include "scene/scene_spec.h"

namespace shearbox::liggghts {

// Every case in protocol::elementary_cases order, its deck and log in `directory`. Never throws
// for a LIGGGHTS failure: that case's rows are unfinished with LIGGGHTS's message as their note.
// max_overlap_ratio is not measured (NaN: absent in compare.json).
std::vector<protocol::ElementaryResult> run_liggghts_elementary_cases(const protocol::ElementaryParameters& parameters,
                                                                      const scene::DemNumerics& numerics,
                                                                      const LaunchOptions& launch,
                                                                      const std::filesystem::path& directory);

}  // namespace shearbox::liggghts
