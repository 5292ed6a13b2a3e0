#include "protocol/direct_shear.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "protocol/free_protocol.h"
#include "protocol/measurements.h"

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

// Forces of one step, summed over a record interval.
struct ForceSums {
  std::int64_t steps = 0;
  double normal_force = 0.0;
  double shear_force = 0.0;
  std::array<double, 5> shear_force_parts{};
  double plate_force_z = 0.0;
  double bottom_force_z = 0.0;
  double lower_box_force_x = 0.0;
  double max_overlap_ratio = 0.0;
};

// The run's fixed quantities and the running state shared by the stages. As the engine's step
// hook it applies the plate's law and takes the measurements after every step.
class DirectShearRun final : private StepHook {
 public:
  DirectShearRun(Engine& engine, const BuiltWorld& built, const ShearBoxWalls& walls, const scene::SceneSpec& scene,
                 RunObserver& observer)
      : engine_(engine),
        built_(built),
        walls_(walls),
        scene_(scene),
        observer_(observer),
        plate_(walls.plate, scene.shear_box->plate_mass, built.world.gravity.z()),
        gravity_(-built.world.gravity.z()),
        record_every_(steps_between_records(scene.output.interval, engine.time_step())) {
    double diameter_sum = 0.0;
    double mass_sum = 0.0;
    for (std::size_t b = 0; b < built.world.bodies.size(); ++b) {
      diameter_sum += built.origins[b].diameter;
      mass_sum += built.world.bodies[b].mass;
      const auto& body = built.world.bodies[b];
      double reach = 0.0;
      for (std::size_t s = 0; s < body.sphere_radii.size(); ++s)
        reach = std::max(reach, body.sphere_offsets[s].norm() + body.sphere_radii[s]);
      body_reach_.push_back(reach);
      particle_volume_ += body.mass / built.world.materials[static_cast<std::size_t>(body.material)].density;
    }
    const double count = static_cast<double>(built.world.bodies.size());
    mean_diameter_ = diameter_sum / count;
    mean_mass_ = mass_sum / count;
  }

  DirectShearResult run(const DirectShearOptions& options) {
    result_.mean_diameter = mean_diameter_;
    observer_.record(engine_);
    if (options.from_state) {
      plate_.set_velocity(engine_, options.plate_velocity);
      load_ = scene_.protocol.normal_load;
      if (options.reequilibrate) {
        const double before = plate_.height(engine_);
        loading(false);
        if (result_.interrupted) return result_;
        result_.reequilibration_plate_change = plate_.height(engine_) - before;
      }
    } else {
      growth();
      if (result_.interrupted) return result_;
      loading(true);
      if (result_.interrupted) return result_;
      if (options.after_loading) options.after_loading(engine_, plate_.velocity());
    }
    after_loading_figures();
    shear();
    return result_;
  }

 private:
  // After each step: the plate's law, the measurements, and the stage's setting for the next step.
  bool after_step(Engine&) override {
    ++stage_step_;
    if (stage_ == ShearStage::shear) shear_steps_ = stage_step_;
    if (plate_free_) plate_.advance(engine_, load_, engine_.time_step());
    accumulate();
    if (next_step_) next_step_(stage_step_ + 1);
    if (observer_.stop_requested()) result_.interrupted = true;
    return !result_.interrupted;
  }

  void accumulate() {
    auto x_force = [&](int wall) { return engine_.wall_force(wall).x(); };
    const std::array<double, 5> parts{x_force(walls_.upper_x_minus), x_force(walls_.upper_x_plus),
                                      x_force(walls_.upper_y_minus) + x_force(walls_.upper_y_plus),
                                      x_force(walls_.plate), x_force(walls_.upper_flange)};
    double shear_force = 0.0;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      sums_.shear_force_parts[i] += parts[i];
      shear_force += parts[i];
    }
    double lower_x = 0.0;
    for (const int wall : walls_.lower_box()) lower_x += x_force(wall);
    const double normal_force = load_ + plate_.weight() + upper_particle_weight();  // Eq. 14
    sums_.shear_force += shear_force;
    sums_.normal_force += normal_force;
    sums_.plate_force_z += engine_.wall_force(walls_.plate).z();
    sums_.bottom_force_z += engine_.wall_force(walls_.bottom).z();
    sums_.lower_box_force_x += lower_x;
    ++sums_.steps;
    const double overlap = engine_.contact_statistics().max_overlap_ratio;
    sums_.max_overlap_ratio = std::max(sums_.max_overlap_ratio, overlap);
    stage_max_overlap_ = std::max(stage_max_overlap_, overlap);
    if (stage_ == ShearStage::shear) {
      const double x = shear_displacement();
      const auto& window = scene_.protocol.average_window;
      if (x >= window[0] && x <= window[1]) {
        window_mu_sum_ += shear_force / normal_force;
        window_plate_force_sum_ += engine_.wall_force(walls_.plate).z();
        window_shear_sum_ += shear_force;
        window_lower_sum_ += lower_x;
        ++window_steps_;
      }
    }
  }

  // W_M: the weight of the particles whose centre of mass is above the shear plane.
  double upper_particle_weight() const {
    const BodyStateView view = engine_.bodies();
    double weight = 0.0;
    for (std::size_t b = 0; b < view.position.size(); ++b)
      if (view.position[b].z() > 0.0) weight += built_.world.bodies[b].mass;
    return weight * gravity_;
  }

  double shear_displacement() const {
    return static_cast<double>(shear_steps_) * engine_.time_step() * scene_.protocol.shear_velocity;
  }

  void record_series() {
    if (sums_.steps == 0) return;
    const double n = static_cast<double>(sums_.steps);
    ShearSeriesRecord r;
    r.time = engine_.time();
    r.stage = stage_name(stage_);
    r.shear_displacement = shear_displacement();
    r.x_star = r.shear_displacement / mean_diameter_;
    r.plate_z = plate_.height(engine_);
    r.z_star = stage_ == ShearStage::shear ? (r.plate_z - plate_z_at_shear_start_) / mean_diameter_ : 0.0;
    r.normal_force = sums_.normal_force / n;
    r.shear_force = sums_.shear_force / n;
    r.mu_b = r.shear_force / r.normal_force;
    r.contacts = engine_.contact_statistics().contact_count;
    r.max_overlap_ratio = sums_.max_overlap_ratio;
    r.kinetic_energy = mechanical_energy(engine_, built_.world).kinetic();
    last_kinetic_energy_ = r.kinetic_energy;
    for (std::size_t i = 0; i < r.shear_force_parts.size(); ++i) r.shear_force_parts[i] = sums_.shear_force_parts[i] / n;
    r.plate_force_z = sums_.plate_force_z / n;
    r.bottom_force_z = sums_.bottom_force_z / n;
    r.lower_box_force_x = sums_.lower_box_force_x / n;
    observer_.series(r);
    observer_.record(engine_);
    overlaps_.sample(engine_);
    if (stage_ == ShearStage::shear && r.mu_b > result_.mu_b_peak) {
      result_.mu_b_peak = r.mu_b;
      result_.x_star_at_peak = r.x_star;
    }
    sums_ = ForceSums{};
  }

  void begin_stage(ShearStage stage, bool plate_free) {
    stage_ = stage;
    stage_step_ = 0;
    plate_free_ = plate_free;
    next_step_ = nullptr;
    stage_start_ = std::chrono::steady_clock::now();
    stage_start_steps_ = engine_.steps_taken();
    stage_max_overlap_ = 0.0;
    overlaps_ = OverlapStatistics{};
    sums_ = ForceSums{};
  }

  void end_stage() {
    record_series();
    StageFigures& figures = result_.stages[static_cast<std::size_t>(stage_)];
    figures.steps = engine_.steps_taken() - stage_start_steps_;
    figures.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - stage_start_).count();
    figures.end_time = engine_.time();
    figures.max_overlap_ratio = stage_max_overlap_;
    figures.overlap_ratio_p99 = overlaps_.percentile(0.99);
  }

  // Steps `count` times in chunks that end at the records; `at_record` may end the stage early.
  template <class AtRecord>
  void run_steps(std::int64_t count, AtRecord at_record) {
    const std::int64_t first = stage_step_;
    while (stage_step_ - first < count) {
      const std::int64_t to_record = record_every_ - stage_step_ % record_every_;
      engine_.step(std::min(to_record, count - (stage_step_ - first)), this);
      if (result_.interrupted) return;
      if (stage_step_ % record_every_ != 0) continue;
      record_series();
      observer_.progress(stage_name(stage_), static_cast<double>(stage_step_ - first) / static_cast<double>(count),
                         engine_);
      if (at_record(stage_step_ - first)) return;
    }
  }
  void run_steps(std::int64_t count) {
    run_steps(count, [](std::int64_t) { return false; });
  }

  std::int64_t steps_for(double duration) const { return std::llround(duration / engine_.time_step()); }

  void growth() {
    begin_stage(ShearStage::growth, false);
    plate_.hold(engine_);
    const auto& growth = scene_.protocol.growth;
    const std::int64_t growth_steps = std::max<std::int64_t>(1, steps_for(growth.duration));
    const double initial = growth.initial_size_factor;
    // Step n runs at the size of n / growth_steps; the last exactly at full size (initial +
    // (1 - initial) need not round to 1).
    auto size_at = [=](std::int64_t n) {
      return n >= growth_steps ? 1.0
                               : initial + (1.0 - initial) * static_cast<double>(n) / static_cast<double>(growth_steps);
    };
    engine_.set_size_scale(size_at(1));
    next_step_ = [&, size_at, growth_steps](std::int64_t n) {
      if (n <= growth_steps) engine_.set_size_scale(size_at(n));
    };
    run_steps(growth_steps + steps_for(growth.settle_time));
    end_stage();
  }

  // fresh: lower the plate onto the packing and ramp the load up; else (a packing from another
  // engine, already under load) keep the plate where it is, under the full load.
  void loading(bool fresh) {
    begin_stage(ShearStage::loading, true);
    const BodyStateView view = engine_.bodies();
    if (fresh) {
      // Lower the plate onto the highest particle, so the load does not drop it from the box top.
      double top = -std::numeric_limits<double>::infinity();
      for (std::size_t b = 0; b < view.position.size(); ++b)
        top = std::max(top, view.position[b].z() + body_reach_[b]);
      if (top < plate_.height(engine_)) engine_.move_wall(walls_.plate, Eigen::Vector3d(0.0, 0.0, top));
      plate_.hold(engine_);
    }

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
    load_ = load_at(1);
    next_step_ = [&, load_at](std::int64_t n) { load_ = load_at(n); };
    run_steps(max_steps, [&](std::int64_t n) {
      result_.loading_converged = n >= min_steps &&
                                  last_kinetic_energy_ < energy_bound &&
                                  std::abs(plate_.velocity()) < speed_bound;
      return result_.loading_converged;
    });
    load_ = load;
    end_stage();
  }

  void after_loading_figures() {
    const double plate_z = plate_.height(engine_);
    result_.plate_z_after_loading = plate_z;
    const auto& box = *scene_.shear_box;
    const double height = plate_z - shear_box_levels(box).bottom;
    result_.packing_fraction = particle_volume_ / (box.length * box.width * height);
    result_.coordination_number = 2.0 * static_cast<double>(engine_.contact_statistics().particle_contact_count) /
                                  static_cast<double>(built_.world.bodies.size());
  }

  void shear() {
    begin_stage(ShearStage::shear, true);
    plate_z_at_shear_start_ = plate_.height(engine_);
    const Eigen::Vector3d velocity(scene_.protocol.shear_velocity, 0.0, 0.0);
    for (const int wall : walls_.lower_box()) engine_.set_wall_velocity(wall, velocity);
    const std::int64_t steps =
        std::llround(scene_.protocol.shear_displacement / (scene_.protocol.shear_velocity * engine_.time_step()));
    run_steps(steps);
    for (const int wall : walls_.lower_box()) engine_.set_wall_velocity(wall, Eigen::Vector3d::Zero());
    end_stage();

    result_.dilation_final = (plate_.height(engine_) - plate_z_at_shear_start_) / mean_diameter_;
    if (window_steps_ > 0) {
      const double n = static_cast<double>(window_steps_);
      result_.mu_b_mean = window_mu_sum_ / n;
      result_.plate_force_mean = window_plate_force_sum_ / n;
      // At rest the particles carry the load and the plate's weight.
      const double plate_load = scene_.protocol.normal_load + plate_.weight();
      result_.plate_force_error = std::abs(result_.plate_force_mean - plate_load) / plate_load;
      result_.lower_box_force_x_mean = window_lower_sum_ / n;
      result_.shear_balance_error = std::abs(window_shear_sum_ + window_lower_sum_) / std::abs(window_shear_sum_);
    }
    result_.escaped_particles = escaped_particles();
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
  const BuiltWorld& built_;
  const ShearBoxWalls& walls_;
  const scene::SceneSpec& scene_;
  RunObserver& observer_;
  TopPlate plate_;
  double gravity_;  // m/s^2, |g|
  std::int64_t record_every_;
  std::vector<double> body_reach_;
  double particle_volume_ = 0.0;
  double mean_diameter_ = 0.0;
  double mean_mass_ = 0.0;

  ShearStage stage_ = ShearStage::growth;
  std::chrono::steady_clock::time_point stage_start_;
  std::int64_t stage_start_steps_ = 0;
  double stage_max_overlap_ = 0.0;
  OverlapStatistics overlaps_;
  ForceSums sums_;
  double load_ = 0.0;  // N, applied now
  std::int64_t shear_steps_ = 0;
  std::int64_t stage_step_ = 0;  // steps taken in the current stage
  double last_kinetic_energy_ = 0.0;  // J, of the last record
  bool plate_free_ = false;      // the plate follows its law (loading, shear) or is held
  std::function<void(std::int64_t)> next_step_;  // the stage's setting for step n, or empty
  double plate_z_at_shear_start_ = 0.0;
  double window_mu_sum_ = 0.0;
  double window_plate_force_sum_ = 0.0;
  double window_shear_sum_ = 0.0;
  double window_lower_sum_ = 0.0;
  std::int64_t window_steps_ = 0;
  DirectShearResult result_;
};

}  // namespace

DirectShearResult run_direct_shear(Engine& engine, const BuiltWorld& built, const ShearBoxWalls& walls,
                                   const scene::SceneSpec& scene, const DirectShearOptions& options,
                                   RunObserver& observer) {
  DirectShearRun run(engine, built, walls, scene, observer);
  return run.run(options);
}

}  // namespace shearbox::protocol
