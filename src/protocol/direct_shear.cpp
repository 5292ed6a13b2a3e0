#include "protocol/direct_shear.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "protocol/free_protocol.h"
#include "protocol/measurements.h"
#include "protocol/normal_control.h"

namespace shearbox::protocol {

const char* stage_name(ShearStage stage) {
  switch (stage) {
    case ShearStage::growth:
      return "growth";
    case ShearStage::loading:
      return "loading";
    case ShearStage::shear:
      return "shear";
  }
  return "";
}

namespace {

// Steps between two checks (particles out of the box, loading's convergence): fixed, so that
// output.interval changes what is written, not what happens; counted in steps, so that the
// similarity scale (which scales the time step with the time) leaves the checks where they are.
constexpr std::int64_t kCheckEvery = 100;

// The run's fixed quantities and its progress (direct_shear.h). As the engine's step hook it
// applies the plate's law and takes the measurements after every step.
class DirectShearRun final : private StepHook {
 public:
  DirectShearRun(Engine& engine, const WorldDefinition& built, const ShearBoxWalls& walls, const scene::SceneSpec& scene,
                 const DirectShearOptions& options, RunObserver& observer)
      : engine_(engine),
        built_(built),
        walls_(walls),
        scene_(scene),
        options_(options),
        observer_(observer),
        plate_(walls.plate, scene.shear_box->plate_mass, built.gravity.z()),
        control_(scene.protocol),
        gravity_(-built.gravity.z()),
        record_every_(steps_between_records(scene.output.interval, engine.time_step())) {
    double diameter_sum = 0.0;
    double mass_sum = 0.0;
    for (std::size_t b = 0; b < built.bodies.size(); ++b) {
      diameter_sum += built.bodies[b].scale;
      mass_sum += built.bodies[b].mass;
      body_mass_.push_back(built.bodies[b].mass);
      const auto& body = built.bodies[b];
      double reach = 0.0;
      for (std::size_t s = 0; s < body.sphere_count(); ++s)
        reach = std::max(reach, body.sphere_offset(s).norm() + body.sphere_radius(s));
      body_reach_.push_back(reach);
      particle_volume_ += body.mass / built.materials[static_cast<std::size_t>(body.material)].density;
    }
    const double count = static_cast<double>(built.bodies.size());
    mean_diameter_ = diameter_sum / count;
    mean_mass_ = mass_sum / count;
    const WallDefinition& upper_side = built.walls[static_cast<std::size_t>(walls.upper_x_minus)];
    side_wall_top_ = upper_side.point.z() + upper_side.half_length_v;
  }

  // The stages in order. A resumed run skips the stages before the checkpoint's and continues
  // that one where it stopped; `enters(s)` says whether stage s starts afresh.
  DirectShearResult run() {
    const DirectShearCheckpoint* resume = options_.resume;
    if (resume) restore(*resume);
    else observer_.record(engine_);
    if (options_.checkpoint_every > 0.0) schedule_next_checkpoint();
    p_.result.mean_diameter = mean_diameter_;
    const auto skips = [&](ShearStage s) { return resume && s < resume->progress.stage; };
    const auto enters = [&](ShearStage s) { return !resume || s != resume->progress.stage; };
    if (options_.from_state) {
      if (!resume) {
        plate_.set_velocity(engine_, options_.plate_velocity);
        p_.plate_velocity = plate_.velocity();
        p_.load = scene_.protocol.normal_load;
      }
      if (options_.reequilibrate && !skips(ShearStage::loading)) {
        if (enters(ShearStage::loading)) p_.plate_z_before_reequilibration = plate_.height(engine_);
        loading(false, enters(ShearStage::loading));
        if (stopped_) return p_.result;
        p_.result.reequilibration_plate_change = plate_.height(engine_) - p_.plate_z_before_reequilibration;
      }
    } else {
      if (!skips(ShearStage::growth)) {
        growth(enters(ShearStage::growth));
        if (stopped_) return p_.result;
      }
      if (!skips(ShearStage::loading)) {
        loading(true, enters(ShearStage::loading));
        if (stopped_) return p_.result;
        if (options_.after_loading) options_.after_loading(engine_, plate_.velocity());
      }
    }
    if (enters(ShearStage::shear)) after_loading_figures();
    shear(enters(ShearStage::shear));
    return p_.result;
  }

 private:
  // The engine restores itself whole (walls and sizes included); the protocol then sets the
  // wall velocities the stage gives (an engine that floats the plate takes it up again).
  void restore(const DirectShearCheckpoint& checkpoint) {
    p_ = checkpoint.progress;
    p_.result.interrupted = false;
    engine_.restore_state(checkpoint.engine);
    plate_.set_velocity(engine_, p_.plate_velocity);
    if (p_.stage == ShearStage::shear) set_lower_box_velocity(scene_.protocol.shear_velocity);
    stage_start_ = std::chrono::steady_clock::now();
  }

  DirectShearCheckpoint checkpoint() const {
    DirectShearCheckpoint c;
    c.progress = p_;
    c.progress.stage_wall_time_s = stage_wall_time();
    c.engine = engine_.save_state();
    return c;
  }

  void write_checkpoint() {
    if (!options_.write_checkpoint) return;
    options_.write_checkpoint(checkpoint());
    if (options_.checkpoint_every > 0.0) schedule_next_checkpoint();
  }

  // The first multiple of checkpoint_every after now.
  void schedule_next_checkpoint() {
    const double every = options_.checkpoint_every;
    next_checkpoint_time_ = (std::floor(engine_.time() / every) + 1.0) * every;
  }

  // After each step: the plate's law, the measurements, and the stage's setting for the next step.
  bool after_step(Engine&) override {
    ++p_.stage_step;
    if (p_.stage == ShearStage::shear) p_.shear_steps = p_.stage_step;
    if (p_.plate_free) {
      plate_.advance(engine_, p_.load, engine_.time_step());
      p_.plate_velocity = plate_.velocity();
    }
    if (p_.stage == ShearStage::loading) {
      // A packing that stored energy against the held plate throws it once loading frees it.
      const double plate_z = plate_.height(engine_);
      p_.loading_lowest_plate_z = std::min(p_.loading_lowest_plate_z, plate_z);
      p_.result.plate_rise_in_loading = std::max(p_.result.plate_rise_in_loading, plate_z - p_.loading_lowest_plate_z);
    }
    accumulate();
    if (next_step_) next_step_(p_.stage_step + 1);
    if (observer_.stop_requested()) p_.result.interrupted = true;
    return !p_.result.interrupted;
  }

  void accumulate() {
    auto x_force = [&](int wall) { return engine_.wall_force(wall).x(); };
    const std::array<double, 5> parts{x_force(walls_.upper_x_minus), x_force(walls_.upper_x_plus),
                                      x_force(walls_.upper_y_minus) + x_force(walls_.upper_y_plus),
                                      x_force(walls_.plate), x_force(walls_.upper_flange)};
    ForceSums& sums = p_.sums;
    double shear_force = 0.0;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      sums.shear_force_parts[i] += parts[i];
      shear_force += parts[i];
    }
    double lower_x = 0.0;
    for (const int wall : walls_.lower_box()) lower_x += x_force(wall);
    const double plate_load =
        p_.stage == ShearStage::shear ? control_.plate_load(plate_, engine_, p_.load) : p_.load + plate_.weight();
    const double normal_force = plate_load + upper_particle_weight();  // Eq. 14, normal_control.h
    sums.shear_force += shear_force;
    sums.normal_force += normal_force;
    sums.plate_force_z += engine_.wall_force(walls_.plate).z();
    sums.bottom_force_z += engine_.wall_force(walls_.bottom).z();
    sums.lower_box_force_x += lower_x;
    ++sums.steps;
    const double overlap = engine_.contact_statistics().max_overlap_ratio;
    sums.max_overlap_ratio = std::max(sums.max_overlap_ratio, overlap);
    p_.stage_max_overlap = std::max(p_.stage_max_overlap, overlap);
    if (p_.stage == ShearStage::shear) {
      const double x = shear_displacement();
      const auto& window = scene_.protocol.average_window;
      if (x >= window[0] && x <= window[1]) {
        p_.window_mu_sum += shear_force / normal_force;
        p_.window_plate_force_sum += engine_.wall_force(walls_.plate).z();
        p_.window_shear_sum += shear_force;
        p_.window_lower_sum += lower_x;
        p_.window_plate_load_sum += plate_load;
        ++p_.window_steps;
      }
    }
  }

  // W_M: the weight of the particles whose centre of mass is above the shear plane.
  double upper_particle_weight() const {
    const BodyStateView view = engine_.bodies();
    double weight = 0.0;
    for (std::size_t b = 0; b < view.position.size(); ++b)
      if (view.position[b].z() > 0.0) weight += body_mass_[b];
    return weight * gravity_;
  }

  double shear_displacement() const {
    return static_cast<double>(p_.shear_steps) * engine_.time_step() * scene_.protocol.shear_velocity;
  }

  void record_series() {
    const ForceSums& sums = p_.sums;
    if (sums.steps == 0) return;
    const double n = static_cast<double>(sums.steps);
    ShearSeriesRecord r;
    r.time = engine_.time();
    r.stage = stage_name(p_.stage);
    r.shear_displacement = shear_displacement();
    r.x_star = r.shear_displacement / mean_diameter_;
    r.plate_z = plate_.height(engine_);
    r.z_star = p_.stage == ShearStage::shear ? (r.plate_z - p_.plate_z_at_shear_start) / mean_diameter_ : 0.0;
    r.normal_force = sums.normal_force / n;
    r.shear_force = sums.shear_force / n;
    r.mu_b = r.shear_force / r.normal_force;
    r.contacts = engine_.contact_statistics().contact_count;
    r.max_overlap_ratio = sums.max_overlap_ratio;
    r.kinetic_energy = mechanical_energy(engine_, built_).kinetic();
    p_.last_kinetic_energy = r.kinetic_energy;  // the stage's last record sets the after-stage figures
    for (std::size_t i = 0; i < r.shear_force_parts.size(); ++i) r.shear_force_parts[i] = sums.shear_force_parts[i] / n;
    r.plate_force_z = sums.plate_force_z / n;
    r.bottom_force_z = sums.bottom_force_z / n;
    r.lower_box_force_x = sums.lower_box_force_x / n;
    observer_.series(r);
    observer_.record(engine_);
    p_.overlaps.sample(engine_);
    if (p_.stage == ShearStage::shear) record_shear_path(r);
    if (p_.stage == ShearStage::shear && r.mu_b > p_.result.mu_b_peak) {
      p_.result.mu_b_peak = r.mu_b;
      p_.result.x_star_at_peak = r.x_star;
    }
    p_.sums = ForceSums{};
  }

  // The lab's point of a shear record (lab_figures.h), and the fabric when tau reaches a new peak.
  void record_shear_path(const ShearSeriesRecord& r) {
    std::vector<ShearPathPoint>& path = p_.result.shear_path;
    const double area = scene_.shear_box->length * scene_.shear_box->width;
    const ShearPathPoint point{r.shear_displacement, r.plate_z - p_.plate_z_at_shear_start, r.normal_force / area,
                               r.shear_force / area};
    const bool peak = std::none_of(path.begin(), path.end(), [&](const ShearPathPoint& q) { return q.tau >= point.tau; });
    path.push_back(point);
    if (peak) p_.result.fabric_at_peak = measure_fabric(engine_);
  }

  // Starts a stage afresh (`enter`), or only sets the clock when it continues from a checkpoint.
  void begin_stage(ShearStage stage, bool plate_free, bool enter) {
    next_step_ = nullptr;
    if (!enter) return;
    p_.stage = stage;
    p_.stage_step = 0;
    p_.plate_free = plate_free;
    stage_start_ = std::chrono::steady_clock::now();
    p_.stage_wall_time_s = 0.0;
    p_.stage_start_steps = engine_.steps_taken();
    p_.stage_max_overlap = 0.0;
    p_.overlaps = OverlapStatistics{};
    p_.sums = ForceSums{};
  }

  double stage_wall_time() const {
    return p_.stage_wall_time_s + std::chrono::duration<double>(std::chrono::steady_clock::now() - stage_start_).count();
  }

  // The stage's last (partial) record and its figures. A stage cut short keeps its partial
  // record interval for a resumed run (the checkpoint has it), so only its figures so far are
  // set, for the interrupted run's summary.
  void end_stage() {
    if (!stopped_) record_series();
    StageFigures& figures = p_.result.stages[static_cast<std::size_t>(p_.stage)];
    figures.steps = engine_.steps_taken() - p_.stage_start_steps;
    figures.wall_time_s = stage_wall_time();
    figures.end_time = engine_.time();
    figures.max_overlap_ratio = p_.stage_max_overlap;
    figures.overlap_ratio_p99 = p_.overlaps.percentile(0.99);
  }

  // Steps until the stage has taken `count` steps, in chunks that end at the records and at the
  // checks; at each check (every kCheckEvery steps of the stage, whatever output.interval is, so
  // the physics does not depend on it) the escape check runs and `at_check(stage_step)` may end
  // the stage early (loading's convergence). An interrupt stops the stage after the
  // step under way and writes a checkpoint, after the record if one fell due at that step (the
  // record reads the engine's contact statistics of the step, which a restored engine lacks);
  // if that record ends the stage, the next stage stops after its first step instead.
  template <class AtCheck>
  void run_steps(std::int64_t count, AtCheck at_check) {
    while (p_.stage_step < count) {
      const std::int64_t to_record = record_every_ - p_.stage_step % record_every_;
      const std::int64_t to_check = kCheckEvery - p_.stage_step % kCheckEvery;
      throw_if_faulted(engine_.step(std::min({to_record, to_check, count - p_.stage_step}), this));
      const bool at_record = p_.stage_step % record_every_ == 0;
      if (at_record) {
        record_series();
        observer_.progress(stage_name(p_.stage), static_cast<double>(p_.stage_step) / static_cast<double>(count),
                           engine_);
      }
      if (p_.stage_step % kCheckEvery == 0) {
        if (p_.stage != ShearStage::growth) stop_if_particles_escaped();
        p_.last_kinetic_energy = mechanical_energy(engine_, built_).kinetic();
        if (at_check(p_.stage_step)) return;
      }
      if (at_record) {
        if (!p_.result.interrupted && options_.checkpoint_every > 0.0 && p_.stage_step < count &&
            engine_.time() >= next_checkpoint_time_)
          write_checkpoint();
      }
      if (p_.result.interrupted) {
        write_checkpoint();
        stopped_ = true;
        return;
      }
    }
  }
  void run_steps(std::int64_t count) {
    run_steps(count, [](std::int64_t) { return false; });
  }

  std::int64_t steps_for(double duration) const { return std::llround(duration / engine_.time_step()); }

  void set_lower_box_velocity(double velocity) {
    for (const int wall : walls_.lower_box()) engine_.set_wall_velocity(wall, Eigen::Vector3d(velocity, 0.0, 0.0));
  }

  // The packing stage: the particles grow to full size over growth.duration, or with packing
  // "pour" fall at full size from the column for pour.duration; then settle for settle_time.
  void growth(bool enter) {
    begin_stage(ShearStage::growth, false, enter);
    const auto& protocol = scene_.protocol;
    const bool pour = protocol.packing == scene::PackingMethod::pour;
    const std::int64_t fill_steps =
        std::max<std::int64_t>(1, steps_for(pour ? protocol.pour.duration : protocol.growth.duration));
    if (enter) {
      plate_.hold(engine_);
      p_.plate_velocity = 0.0;
    }
    if (!pour) {
      const double initial = protocol.growth.initial_size_factor;
      // Step n runs at the size of n / fill_steps; the last exactly at full size (initial +
      // (1 - initial) need not round to 1).
      auto size_at = [=](std::int64_t n) {
        return n >= fill_steps ? 1.0
                               : initial + (1.0 - initial) * static_cast<double>(n) / static_cast<double>(fill_steps);
      };
      if (enter) engine_.set_size_scale(size_at(1));
      next_step_ = [&, size_at, fill_steps](std::int64_t n) {
        if (n <= fill_steps) engine_.set_size_scale(size_at(n));
      };
    }
    run_steps(fill_steps + steps_for(protocol.growth.settle_time));
    end_stage();
  }

  // fresh: lower the plate onto the packing and ramp the load up; else (a packing from another
  // engine, already under load) keep the plate where it is, under the full load.
  void loading(bool fresh, bool enter) {
    begin_stage(ShearStage::loading, true, enter);
    const BodyStateView view = engine_.bodies();
    if (fresh && enter) {
      // F_0, from the last step of growth, before the plate moves.
      p_.result.plate_force_after_growth = std::max(0.0, plate_.particle_force(engine_));
      // Lower the plate onto the highest particle, so the load does not drop it from the box top.
      double top = -std::numeric_limits<double>::infinity();
      for (std::size_t b = 0; b < view.position.size(); ++b)
        top = std::max(top, view.position[b].z() + body_reach_[b]);
      if (top < plate_.height(engine_)) engine_.move_wall(walls_.plate, Eigen::Vector3d(0.0, 0.0, top));
      plate_.hold(engine_);
      p_.plate_velocity = 0.0;
    }
    if (enter) p_.loading_lowest_plate_z = plate_.height(engine_);

    const auto& loading = scene_.protocol.loading;
    const double load = scene_.protocol.normal_load;
    const std::int64_t ramp_steps = fresh ? steps_for(loading.ramp_duration) : 0;
    const std::int64_t min_steps = std::max(ramp_steps, steps_for(loading.min_duration));
    const std::int64_t max_steps = std::max(min_steps, steps_for(loading.max_duration));
    const double energy_bound = loading.kinetic_energy_fraction * mean_mass_ * gravity_ * mean_diameter_ *
                                static_cast<double>(view.position.size());
    const double speed_bound = loading.plate_speed_fraction * std::sqrt(gravity_ * mean_diameter_);
    // Step n presses with the load of n / ramp_steps.
    auto load_at = [=](std::int64_t n) {
      return ramp_steps > 0 ? load * std::min(1.0, static_cast<double>(n) / static_cast<double>(ramp_steps)) : load;
    };
    if (enter) p_.load = load_at(1);
    next_step_ = [&, load_at](std::int64_t n) { p_.load = load_at(n); };
    run_steps(max_steps, [&](std::int64_t n) {
      p_.result.loading_converged = n >= min_steps && p_.last_kinetic_energy < energy_bound &&
                                    std::abs(plate_.velocity()) < speed_bound;
      return p_.result.loading_converged;
    });
    p_.load = load;
    end_stage();
  }

  void after_loading_figures() {
    const double plate_z = plate_.height(engine_);
    p_.result.plate_z_after_loading = plate_z;
    const auto& box = *scene_.shear_box;
    const double height = plate_z - shear_box_levels(box).bottom;
    p_.result.packing_fraction = particle_volume_ / (box.length * box.width * height);
    p_.result.coordination_number = 2.0 * static_cast<double>(engine_.contact_statistics().particle_contact_count) /
                                    static_cast<double>(built_.bodies.size());
    p_.result.fabric_after_loading = measure_fabric(engine_);
    p_.result.kinetic_energy_after_loading = p_.last_kinetic_energy;
  }

  void shear(bool enter) {
    begin_stage(ShearStage::shear, control_.plate_free(), enter);
    if (enter) {
      p_.plate_z_at_shear_start = plate_.height(engine_);
      set_lower_box_velocity(scene_.protocol.shear_velocity);
    }
    control_.begin_shear(plate_, engine_, p_.plate_z_at_shear_start);
    p_.plate_velocity = plate_.velocity();
    const std::int64_t steps =
        std::llround(scene_.protocol.shear_displacement / (scene_.protocol.shear_velocity * engine_.time_step()));
    run_steps(steps);
    set_lower_box_velocity(0.0);
    end_stage();

    DirectShearResult& result = p_.result;
    result.dilation_final = (plate_.height(engine_) - p_.plate_z_at_shear_start) / mean_diameter_;
    if (!result.interrupted) {
      result.force_chains = measure_force_chains(engine_, mean_diameter_);
      result.fabric_final = measure_fabric(engine_);
    }
    result.lab = lab_figures(result.shear_path, scene_.protocol.shear_displacement, scene_.protocol.residual_fraction);
    result.kinetic_energy_final = p_.last_kinetic_energy;
    if (p_.window_steps > 0) {
      const double n = static_cast<double>(p_.window_steps);
      result.mu_b_mean = p_.window_mu_sum / n;
      result.plate_force_mean = p_.window_plate_force_sum / n;
      // At rest the particles carry what presses the plate down (normal_control.h).
      const double plate_load = p_.window_plate_load_sum / n;
      result.plate_force_error = std::abs(result.plate_force_mean - plate_load) / plate_load;
      result.lower_box_force_x_mean = p_.window_lower_sum / n;
      result.shear_balance_error = std::abs(p_.window_shear_sum + p_.window_lower_sum) / std::abs(p_.window_shear_sum);
    }
    result.escaped_particles = escaped_particles();
  }

  // A particle out of the box would next meet a wall from behind, an overlap failure that hides
  // the cause (seen with E x 100, whose packing pushed the plate above the side walls). Checked
  // at each record once the plate is free (a pour's column is above the box until then).
  void stop_if_particles_escaped() const {
    const std::int64_t escaped = escaped_particles();
    if (escaped == 0) return;
    throw NumericalFailure(fmt::format(
        "numerical failure at t = {:.6g} s ({}): {} particle(s) left the box; the plate is at z = {:.6g} m, the side "
        "walls end at {:.6g} m (a packing pushing harder than the load holds it: too stiff, overfilled or too lightly "
        "loaded; a grown packing stores less with /protocol/growth/headroom 0.5)",
        engine_.time(), stage_name(p_.stage), escaped, plate_.height(engine_), side_wall_top_));
  }

  // Particles whose centre of mass is outside the apparatus (both halves, as offset now, and
  // the space under the plate), with half a particle of tolerance.
  std::int64_t escaped_particles() const {
    const auto& box = *scene_.shear_box;
    const double margin = 0.5 * mean_diameter_;
    const double offset = shear_displacement();
    const double plate_z = plate_.height(engine_);
    const double bottom = shear_box_levels(box).bottom;
    const BodyStateView view = engine_.bodies();
    std::int64_t escaped = 0;
    for (const auto& x : view.position) {
      const bool inside = x.z() > bottom - margin && x.z() < plate_z + margin &&
                          std::abs(x.y()) < 0.5 * box.width + margin &&
                          x.x() > -0.5 * box.length - margin && x.x() < 0.5 * box.length + offset + margin;
      if (!inside) ++escaped;
    }
    return escaped;
  }

  Engine& engine_;
  const WorldDefinition& built_;
  const ShearBoxWalls& walls_;
  const scene::SceneSpec& scene_;
  const DirectShearOptions& options_;
  RunObserver& observer_;
  TopPlate plate_;
  ShearNormalControl control_;
  double gravity_;  // m/s^2, |g|
  std::int64_t record_every_;
  std::vector<double> body_reach_;
  // kg [bodies]: read every step (W_M), so flat rather than strided through the body definitions
  std::vector<double> body_mass_;
  double particle_volume_ = 0.0;
  double mean_diameter_ = 0.0;
  double mean_mass_ = 0.0;
  double side_wall_top_ = 0.0;  // m, the top of the upper box's side walls

  DirectShearProgress p_;
  std::function<void(std::int64_t)> next_step_;  // the stage's setting for step n, or empty
  std::chrono::steady_clock::time_point stage_start_ = std::chrono::steady_clock::now();  // of this process
  double next_checkpoint_time_ = 0.0;  // s, simulated; set at the first write
  bool stopped_ = false;  // an interrupt cut a stage short (its checkpoint is written)
};

}  // namespace

DirectShearResult run_direct_shear(Engine& engine, const WorldDefinition& built, const ShearBoxWalls& walls,
                                   const scene::SceneSpec& scene, const DirectShearOptions& options,
                                   RunObserver& observer) {
  DirectShearRun run(engine, built, walls, scene, options, observer);
  return run.run();
}

}  // namespace shearbox::protocol
