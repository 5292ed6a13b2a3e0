// The soft-contact DEM engine behind the protocol's Engine interface.
//
// One step, in order (each a named stage of dem_engine.cpp):
//   1. kick_drift     v += dt/2 F/m, x += dt v; rotation (splitting: L += dt/2 T, free rotor;
//                     paper_euler: Eqs. 8-13); in the same pass over the bodies, their sphere
//                     positions; walls move
//   2. neighbours     rebuild the Verlet lists if some sphere or wall moved too far, laying the
//                     bodies out afresh along a space-filling curve (spatial_order.h)
//   3. forces         every contact slot computes its force (in parallel, own slot only), then
//                     every body gathers its slots in a fixed order: bit-identical for any
//                     thread count and any layout
//   4. kick           in the gather's pass: v += dt/2 F/m (and L += dt/2 T); checks for NaN and
//                     runaway
#pragma once

#include <exception>
#include <memory>

#include "core/engine.h"
#include "core/time_step.h"
#include "dem/dem_model.h"
#include "dem/neighbour_list.h"
#include "dem/rigid_body_integrator.h"
#include "dem/spatial_order.h"
#include "scene/scene_spec.h"

namespace shearbox::dem {

using core::CriticalTimeStep;

class DemEngine final : public protocol::Engine {
 public:
  // Throws std::invalid_argument (naming /numerics/dem/...) for a time step above the limit.
  DemEngine(const protocol::WorldDefinition& world, const scene::DemNumerics& numerics);

  std::string backend_name() const override { return "dem"; }
  double time_step() const override { return laid_out_.time_step; }
  std::int64_t steps_taken() const override { return data_.steps; }
  protocol::StepFaults step(std::int64_t count, protocol::StepHook* hook = nullptr) override;
  protocol::EngineCapabilities capabilities() const override { return {.exact_resume = true, .elastic_energy = true}; }
  protocol::EngineInfo info() const override {
    // The team that ran (1 for a scene too small to share out), not the count asked for.
    return {team_size_, critical_step_.limit, critical_step_.rayleigh, data_.neighbour_builds};
  }

  protocol::BodyStateView bodies() const override;
  std::int64_t sphere_count() const override { return laid_out_.sphere_count(); }

  Eigen::Vector3d wall_force(int wall) const override { return data_.wall_force[wall]; }
  Eigen::Vector3d wall_point(int wall) const override { return data_.wall_point[wall]; }
  void set_wall_velocity(int wall, const Eigen::Vector3d& velocity) override { data_.wall_velocity[wall] = velocity; }
  void move_wall(int wall, const Eigen::Vector3d& point) override { data_.wall_point[wall] = point; }
  // A force added to a body every step until changed (besides gravity and contacts), N (tests).
  void set_external_force(int body, const Eigen::Vector3d& force) {
    if (data_.external_force.empty()) data_.external_force.assign(data_.position.size(), Eigen::Vector3d::Zero());
    data_.external_force[data_.body_slot[body]] = force;
  }
  void set_size_scale(double factor) override;

  // dem_state.cpp: the blob's fields (kStateVersion of the "dem" format) and their list.
  scene::EngineState save_state() const override;
  void restore_state(const scene::EngineState& state) override;

  protocol::ContactStatistics contact_statistics() const override;
  void collect_overlap_ratios(std::vector<double>& ratios) const override;
  double elastic_energy() const override;
  void collect_spheres(std::vector<protocol::SphereView>& spheres) const override;
  void collect_contacts(std::vector<protocol::ContactView>& contacts) const override;

  DemModel model() const { return input_order_model(laid_out_, data_); }  // in input order, as built: a copy
  // The model's arrays in the slot order of data() (tests that read both at slot level).
  const DemModel& laid_out_model() const { return laid_out_; }
  const DemData& data() const { return data_; }
  const CriticalTimeStep& critical_step() const { return critical_step_; }
  int thread_count() const { return threads_; }
  int team_size() const { return team_size_; }  // threads the last step() ran on
  void set_threads(int threads) { threads_ = threads; }

 public:
  // Stage 3 specialised on the scene's contact law and friction (dem_engine.cpp).
  using ForceStage = void (*)(const DemModel&, DemData&);

 private:
  // What one step() call's team shares: the calls asked, and what one thread sets for all.
  struct TeamRun {
    std::int64_t count = 0;
    protocol::StepHook* hook = nullptr;
    protocol::StepFaults faults;
    std::exception_ptr hook_error;  // what the hook threw, carried out of the parallel region
    bool stop = false;
    bool rebuild_now = false;  // this step rebuilds its lists
  };
  void run_steps(TeamRun& run);  // called by each thread of the step's team
  void compute_forces();
  template <bool kClumps>
  void kick_drift();  // and places the spheres, tracking the threads' largest moves since the build
  void gather_and_kick();
  ClumpRotationArrays clump_arrays(std::int64_t first);  // the rotation arrays from body slot `first` on
  protocol::StepFaults faults() const;  // of the step just taken
  void update_sphere_positions();
  void set_body_frames();  // rotation and body_angular_velocity from orientation and angular_velocity
  void rebuild_neighbour_lists();  // laid out afresh; notes the size scale they were built at

  // The model (immutable after construction but for its order), its per-body and per-sphere arrays
  // in the layout's slot order (spatial_order.h), permuted with the data at every neighbour
  // rebuild; model() shows it in input order, a copy made on demand. Held in slot order rather
  // than as a permutation index into an input-order model: the profile
  // (results/bench/profile_layout.md) puts the step's cost in the D1 misses of streaming per-body
  // arrays, and an index would turn every model read of the pair loop and the body passes into a
  // scattered load again, undoing the layout.
  DemModel laid_out_;
  DemData data_;
  CriticalTimeStep critical_step_;
  ForceStage force_stage_ = nullptr;  // chosen once from the features
  NeighbourBuild neighbour_build_;    // a rebuild's parts share it (step: the team searches)
  int threads_ = 1;
  int team_size_ = 1;
  bool in_step_ = false;  // inside step(): size changes wait for the next drift
  // bodies() in input order, as of step shown_step_. The first call gathers them from the layout;
  // while the caller asks every step (the protocol's hook does), each step's kick copies its
  // bodies there in parallel (show_bodies_), so the serial hook finds them ready.
  void show_body(std::size_t slot) const;  // copies the body in `slot` to its input index
  mutable std::vector<Eigen::Vector3d> shown_position_;
  mutable std::vector<Eigen::Quaterniond> shown_orientation_;
  mutable std::vector<Eigen::Vector3d> shown_velocity_;
  mutable std::vector<Eigen::Vector3d> shown_angular_velocity_;
  mutable std::int64_t shown_step_ = -1;
  mutable bool bodies_asked_ = false;  // bodies() was called since the last step began
  bool show_bodies_ = false;           // this step's kick fills the shown arrays
};

}  // namespace shearbox::dem
