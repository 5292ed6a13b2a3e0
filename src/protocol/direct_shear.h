// The `direct_shear` protocol: the paper's three stages on any engine.
//
//   growth   particles inserted at random at initial_size_factor of their size inside the closed
//            box grow linearly to full size over growth.duration, then settle for settle_time.
//            With protocol.packing "pour" this stage (still named "growth" in the outputs) is
//            the pour: no growth; the particles, inserted at full size in the column over the
//            box (shear_box.h), fall for pour.duration, then settle for growth.settle_time
//   loading  the plate is lowered onto the packing and left free (top_plate.h) while the load
//            rises from 0 to P over ramp_duration; the stage ends at steady state: kinetic
//            energy per particle below kinetic_energy_fraction * m g D and plate speed below
//            plate_speed_fraction * sqrt(g D) (m, D the mean particle mass and diameter), once
//            min_duration has passed, or at max_duration (then `loading_converged` is false)
//   shear    the lower box moves at shear_velocity along +x until shear_displacement
//
// Measured (Eqs. 14-16 of the paper): F_N = P + W_P + W_M (W_M: particles whose centre of mass
// is above the shear plane z = 0), F_S = the x-forces of the particles on the upper box (its four
// side walls, the plate and the upper flange, each also reported), mu_b = F_S / F_N, x* = x / D,
// z* = (plate height - plate height when shear starts) / D. Records average the forces over the
// output interval. The shear stage holds the plate as protocol.normal_control says
// (normal_control.h): in constant stiffness P becomes P + k (z_plate - z0); in constant volume
// the plate is held and F_N is measured: F_N = F_z(particles on plate) + W_M.
//
// Checkpoints: the run's mutable state between two steps is one struct, DirectShearProgress;
// with the engine's state blob (Engine::save_state: bodies, walls, size scale, contacts) it is a
// DirectShearCheckpoint, from which a run continues (DirectShearOptions::resume) as if it had
// never stopped: bit for bit on the DEM engine, whose state is complete; on Bullet only
// approximately (its warm-start impulses are not part of its state).
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "core/engine.h"
#include "protocol/fabric.h"
#include "protocol/force_chains.h"
#include "protocol/lab_figures.h"
#include "protocol/measurements.h"
#include "protocol/run_observer.h"
#include "protocol/shear_box.h"
#include "protocol/top_plate.h"
#include "protocol/world_builder.h"
#include "scene/scene_spec.h"

namespace shearbox::protocol {

enum class ShearStage { growth, loading, shear };
const char* stage_name(ShearStage stage);

struct StageFigures {
  std::int64_t steps = 0;
  double wall_time_s = 0.0;
  double end_time = 0.0;             // s, simulated
  double max_overlap_ratio = 0.0;    // largest seen at any step of the stage
  double overlap_ratio_p99 = 0.0;    // over the contacts at the records of the stage
};

struct DirectShearResult {
  std::array<StageFigures, 3> stages;  // growth, loading, shear
  bool loading_converged = false;
  double mean_diameter = 0.0;           // m, D of x* and z*
  double plate_z_after_loading = 0.0;   // m
  double plate_force_after_growth = 0.0;  // N, the packing's push on the held plate when growth ends
  double plate_rise_in_loading = 0.0;     // m, the plate's largest rise above its lowest point so far in loading
  double packing_fraction = 0.0;        // after loading: particle volume / box volume below the plate
  double coordination_number = 0.0;     // after loading: 2 x sphere-sphere contacts / particles
  double mu_b_mean = 0.0;               // over average_window (per-step mu_b)
  double mu_b_peak = 0.0;               // largest record during shear
  double x_star_at_peak = 0.0;
  double dilation_final = 0.0;          // z* at the end
  ForceChainFigures force_chains;       // at the end of shear (force_chains.h); zero if interrupted
  // The lab's figures (lab_figures.h, normal_control.h), set at the end of shear from shear_path.
  LabFigures lab;
  std::vector<ShearPathPoint> shear_path;  // one point per record of the shear stage
  FabricFigures fabric_after_loading;      // fabric.h
  FabricFigures fabric_at_peak;            // at the record of tau_peak
  FabricFigures fabric_final;              // at the end of shear; zero if interrupted
  double kinetic_energy_after_loading = 0.0;  // J, of the rigid clumps (translation and rotation)
  double kinetic_energy_final = 0.0;          // J, idem at the end of shear
  std::int64_t escaped_particles = 0;
  bool interrupted = false;             // stopped by RunObserver::stop_requested
  double reequilibration_plate_change = 0.0;  // m, plate height after - before (0 if none)
  // Checks over the averaging window: the plate's particle force against the load P, and F_S
  // against the x-force on the lower box (Newton's third law through the sample), relative.
  double plate_force_mean = 0.0;        // N
  double plate_force_error = 0.0;       // |plate force - (P + k dz + W_P)| / (P + k dz + W_P); CV: 0
  double lower_box_force_x_mean = 0.0;  // N
  double shear_balance_error = 0.0;     // |F_S + F_lower_x| / |F_S|
};

// Forces of the steps since the last record, summed.
struct ForceSums {
  std::int64_t steps = 0;
  double normal_force = 0.0;                  // N x steps
  double shear_force = 0.0;                   // N x steps
  std::array<double, 5> shear_force_parts{};  // N x steps, as ShearSeriesRecord::shear_force_parts
  double plate_force_z = 0.0;                 // N x steps
  double bottom_force_z = 0.0;                // N x steps
  double lower_box_force_x = 0.0;             // N x steps
  double max_overlap_ratio = 0.0;             // largest over the interval
};

// Everything of a run that changes from step to step besides the engine's own state, as it
// stands between two steps. The stages read and write only this (and the engine), so a copy of
// it with the engine's state blob is a complete checkpoint.
struct DirectShearProgress {
  ShearStage stage = ShearStage::growth;
  std::int64_t stage_step = 0;         // steps taken in the current stage
  std::int64_t stage_start_steps = 0;  // engine steps when the stage began
  double stage_wall_time_s = 0.0;      // s, spent in the stage by earlier processes (resumed runs)
  double stage_max_overlap = 0.0;      // largest overlap ratio of the stage so far
  OverlapStatistics overlaps;          // of the stage's records
  ForceSums sums;                      // the record interval under way
  double load = 0.0;                   // N, P applied now
  double plate_velocity = 0.0;         // m/s
  bool plate_free = false;             // the plate follows its law (loading, shear) or is held
  double plate_z_before_reequilibration = 0.0;  // m (a packing from another engine)
  double loading_lowest_plate_z = 0.0;  // m, the plate's lowest point in loading so far
  std::int64_t shear_steps = 0;
  double last_kinetic_energy = 0.0;    // J, at the last record or check (every 100 steps)
  double plate_z_at_shear_start = 0.0;  // m
  // Sums over the steps of the averaging window.
  double window_mu_sum = 0.0;
  double window_plate_force_sum = 0.0;  // N x steps
  double window_shear_sum = 0.0;        // N x steps
  double window_lower_sum = 0.0;        // N x steps
  double window_plate_load_sum = 0.0;   // N x steps, what presses the plate down: P + k dz + W_P (CV: its force)
  std::int64_t window_steps = 0;
  DirectShearResult result;  // the figures of the stages done so far
};

// A run stopped between two steps: enough to continue it.
struct DirectShearCheckpoint {
  DirectShearProgress progress;
  scene::EngineState engine;  // Engine::save_state
};

struct DirectShearOptions {
  // Start with the shear stage from a packing given in `built` (from a state file).
  bool from_state = false;
  double plate_velocity = 0.0;  // m/s, the plate's velocity in the state
  // A packing made by another engine carries that engine's overlaps: settle it under the full
  // load (a loading stage without the ramp) before shearing, and report the plate's move.
  bool reequilibrate = false;
  // Called once loading is done (for --save-state), with the plate's velocity.
  std::function<void(const Engine&, double plate_velocity)> after_loading;
  // Checkpoints: written at the first record at or after each multiple of checkpoint_every
  // (simulated seconds; 0: none) while a stage goes on, and when an interrupt stops the run.
  double checkpoint_every = 0.0;
  std::function<void(const DirectShearCheckpoint&)> write_checkpoint;
  // Continue from this checkpoint (made by a run of the same scene, world and options) instead
  // of starting; the engine was made from the same world and is otherwise untouched.
  const DirectShearCheckpoint* resume = nullptr;
};

// `built` holds the particles and `walls` the box (add_shear_box_walls). The engine was made
// from built; for a fresh run its size scale is the particles' at insertion (the growth
// stage's initial one, or 1 for a pour).
DirectShearResult run_direct_shear(Engine& engine, const WorldDefinition& built, const ShearBoxWalls& walls,
                                   const scene::SceneSpec& scene, const DirectShearOptions& options,
                                   RunObserver& observer);

}  // namespace shearbox::protocol
