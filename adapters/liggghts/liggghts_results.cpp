#include "liggghts/liggghts_results.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "liggghts/liggghts_process.h"
#include "report/build_provenance.h"
#include "report/csv_writer.h"
#include "report/output_writer.h"
#include "scene/scene_parser.h"

namespace shearbox::liggghts {
namespace {

constexpr std::array<const char*, 3> kStages = {"growth", "loading", "shear"};

struct Row {
  std::int64_t step = 0;
  std::vector<double> values;
};

// An ave/time file: '#' comment lines, then "step value...".
std::vector<Row> read_records(const std::filesystem::path& path, std::size_t columns) {
  std::ifstream in(path);
  if (!in) throw LiggghtsFailure("LIGGGHTS wrote no record file " + path.string());
  std::vector<Row> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    Row row;
    words >> row.step;
    for (double value; words >> value;) row.values.push_back(value);
    if (row.values.size() != columns)
      throw LiggghtsFailure(fmt::format("{}: a row of {} values, expected {}", path.string(), row.values.size(), columns));
    rows.push_back(std::move(row));
  }
  return rows;
}

// What the deck printed into the log: markers, the inserted mass, LIGGGHTS's loop times.
struct LogFacts {
  double inserted_mass = 0.0;  // kg
  bool loading_converged = false;
  std::int64_t shear_start_step = -1;
  std::map<std::string, double> loop_time;          // s of LIGGGHTS's loops, per stage
  std::map<std::string, std::int64_t> loop_steps;   // per stage
};

LogFacts read_log(const std::filesystem::path& path) {
  std::ifstream in(path);
  LogFacts facts;
  std::string stage = "growth";
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("shearbox-stage ", 0) == 0) stage = line.substr(15);
    if (line.rfind("shearbox-loading-converged", 0) == 0) facts.loading_converged = true;
    if (line.rfind("shearbox-shear-start ", 0) == 0) facts.shear_start_step = std::stoll(line.substr(21));
    if (const auto at = line.find("(mass "); at != std::string::npos && line.rfind("INFO: Particle insertion", 0) == 0)
      facts.inserted_mass += std::stod(line.substr(at + 6));
    double seconds = 0.0;
    int procs = 0;
    long long steps = 0;
    if (std::sscanf(line.c_str(), "Loop time of %lf on %d procs for %lld steps", &seconds, &procs, &steps) == 3) {
      facts.loop_time[stage] += seconds;
      facts.loop_steps[stage] += steps;
    }
  }
  return facts;
}

}  // namespace

nlohmann::json convert_liggghts_output(const scene::SceneSpec& scene, const protocol::DirectShearWorld& world,
                                       const LiggghtsDeck& deck, const LiggghtsRun& run,
                                       const std::filesystem::path& directory) {
  const scene::ShearBox& box = *scene.shear_box;
  const scene::Protocol& protocol = scene.protocol;
  const protocol::ShearBoxWalls& walls = world.walls;
  const auto& definition = world.built;
  const double g = definition.gravity.norm();
  const double D = scene.particles.front().diameter.mean;
  const double plate_weight = box.plate_mass * g;
  const double dt = run.time_step;
  const LogFacts log = read_log(directory / kLogFile);
  if (log.shear_start_step < 0) throw LiggghtsFailure("the LIGGGHTS log has no shear stage: " + (directory / kLogFile).string());
  const std::size_t wall_count = deck.wall_names.size();

  std::unique_ptr<report::CsvWriter> series =
      std::make_unique<report::CsvWriter>((directory / "series.csv").string(), report::series_columns());
  std::unique_ptr<report::CsvWriter> walls_csv;
  if (scene.output.walls)
    walls_csv = std::make_unique<report::CsvWriter>((directory / "walls.csv").string(),
                                                    std::vector<std::string>{"t", "wall", "fx", "fy", "fz"});

  std::int64_t steps_total = 0;
  double max_spheres = 0.0, final_in_box = 0.0, plate_z_at_shear_start = 0.0, plate_after_loading = 0.0;
  double contacts_after_loading = 0.0;
  double mu_sum = 0.0, plate_force_sum = 0.0, shear_sum = 0.0, lower_sum = 0.0;
  std::int64_t window_records = 0;
  double mu_peak = -1e300, x_peak = 0.0, z_final = 0.0;
  nlohmann::json stages;
  std::int64_t loading_start_step = 0;
  for (const char* stage : kStages) {
    const std::vector<Row> forces = read_records(directory / force_record_file(stage), 3 * wall_count);
    // The state at each record whose forces cover a whole interval (ave/time skips an interval
    // begun before the stage's fix existed).
    std::map<std::int64_t, std::vector<double>> state_at;
    for (Row& row : read_records(directory / state_record_file(stage), kStateColumns.size()))
      state_at[row.step] = std::move(row.values);
    const bool plate_on = std::string(stage) != "growth";
    const bool shearing = std::string(stage) == "shear";
    if (std::string(stage) == "loading" && !forces.empty()) loading_start_step = forces.front().step - deck.steps_per_record;
    for (std::size_t r = 0; r < forces.size(); ++r) {
      const std::vector<double>& f = forces[r].values;
      const auto state = state_at.find(forces[r].step);
      if (state == state_at.end())
        throw LiggghtsFailure(fmt::format("{} records: no state at step {}", stage, forces[r].step));
      const std::vector<double>& st = state->second;
      const auto force = [&](int wall) { return Eigen::Vector3d(f[3 * wall], f[3 * wall + 1], f[3 * wall + 2]); };
      const double t = static_cast<double>(forces[r].step) * dt;
      const double plate_z = st[0], kinetic = st[1], spheres = st[2], in_box = st[3], contacts = st[4];
      max_spheres = std::max(max_spheres, spheres);
      final_in_box = in_box;
      const double shift = shearing ? protocol.shear_velocity * static_cast<double>(forces[r].step - log.shear_start_step) * dt : 0.0;
      const double ramp = protocol.loading.ramp_duration > 0.0
                              ? std::clamp((t - static_cast<double>(loading_start_step) * dt) / protocol.loading.ramp_duration, 0.0, 1.0)
                              : 1.0;
      const double load = plate_on ? protocol.normal_load * (shearing ? 1.0 : ramp) : 0.0;
      const double upper_weight = st[6] > 0.0 ? log.inserted_mass * g * st[5] / st[6] : 0.0;  // W_M
      const double normal_force = load + (plate_on ? plate_weight : 0.0) + upper_weight;
      const std::array<double, 5> parts{force(walls.upper_x_minus).x(), force(walls.upper_x_plus).x(),
                                        force(walls.upper_y_minus).x() + force(walls.upper_y_plus).x(),
                                        force(walls.plate).x(), force(walls.upper_flange).x()};
      double shear_force = 0.0;
      for (const double part : parts) shear_force += part;
      double lower_x = 0.0;
      for (const int wall : walls.lower_box()) lower_x += force(wall).x();
      const double mu = shear_force / normal_force;
      const double x_star = shift / D;
      const double z_star = shearing ? (plate_z - plate_z_at_shear_start) / D : 0.0;
      series->cell(t).cell(std::string_view(stage)).cell(shift).cell(x_star).cell(plate_z).cell(z_star);
      series->cell(normal_force).cell(shear_force).cell(mu).cell(static_cast<std::int64_t>(std::llround(contacts)));
      series->cell(std::string_view()).cell(kinetic);  // max_overlap_ratio: not reported by LIGGGHTS
      for (const double part : parts) series->cell(part);
      series->cell(force(walls.plate).z()).cell(force(walls.bottom).z()).cell(lower_x);
      series->end_row();
      if (walls_csv)
        for (std::size_t w = 0; w < wall_count; ++w) {
          if (!plate_on && static_cast<int>(w) == walls.plate) continue;  // no plate during the pour
          const Eigen::Vector3d fw = force(static_cast<int>(w));
          walls_csv->cell(t).cell(deck.wall_names[w]).cell(fw.x()).cell(fw.y()).cell(fw.z());
          walls_csv->end_row();
        }
      if (std::string(stage) == "loading") {
        plate_after_loading = plate_z;
        contacts_after_loading = contacts;
        plate_z_at_shear_start = plate_z;
      }
      if (shearing) {
        if (mu > mu_peak) {
          mu_peak = mu;
          x_peak = x_star;
        }
        z_final = z_star;
        if (shift >= protocol.average_window[0] && shift <= protocol.average_window[1]) {
          mu_sum += mu;
          plate_force_sum += force(walls.plate).z();
          shear_sum += shear_force;
          lower_sum += lower_x;
          ++window_records;
        }
      }
    }
    const std::int64_t stage_steps = log.loop_steps.count(stage) ? log.loop_steps.at(stage) : 0;
    steps_total += stage_steps;
    stages[stage] = {{"steps", stage_steps},
                     {"wall_time_s", log.loop_time.count(stage) ? log.loop_time.at(stage) : 0.0},
                     {"end_time", forces.empty() ? 0.0 : static_cast<double>(forces.back().step) * dt}};
  }

  const double bodies = max_spheres / static_cast<double>(deck.spheres_per_body);
  const double particle_density =
      definition.materials[static_cast<std::size_t>(protocol::material_index(scene, scene.particles.front().material))].density;
  const double below_plate = box.length * box.width * (plate_after_loading - protocol::shear_box_levels(box).bottom);
  const double plate_load = protocol.normal_load + plate_weight;
  double loop_time = 0.0;
  for (const auto& [stage, seconds] : log.loop_time) loop_time += seconds;
  const double per_second = loop_time > 0.0 ? static_cast<double>(steps_total) / loop_time : 0.0;

  nlohmann::json summary;
  summary["backend"] = "liggghts";
  summary["scalar_bytes"] = 8;
  summary["protocol"] = "direct_shear";
  summary["steps"] = steps_total;
  summary["time_step"] = dt;
  summary["simulated_time"] = static_cast<double>(steps_total) * dt;
  summary["threads"] = 1;
  summary["ranks"] = run.ranks;
  summary["bodies"] = static_cast<std::int64_t>(std::llround(bodies));
  summary["spheres"] = static_cast<std::int64_t>(std::llround(max_spheres));
  summary["wall_time_s"] = run.wall_time_s;
  summary["liggghts_loop_time_s"] = loop_time;
  summary["sphere_steps_per_s"] = max_spheres * per_second;
  summary["body_steps_per_s"] = bodies * per_second;
  summary["provenance"] = {{"version", SHEARBOX_VERSION},
                           {"git_commit", report::build_git_commit()},
                           {"scene_hash", scene::scene_hash(scene)},
                           {"liggghts_deck", kDeckFile}};
  summary["interrupted"] = false;
  if (window_records > 0) summary["mu_b_mean"] = mu_sum / static_cast<double>(window_records);
  summary["mu_b_peak"] = mu_peak;
  summary["x_star_at_peak"] = x_peak;
  summary["dilation_final"] = z_final;
  summary["packing_fraction"] = log.inserted_mass / particle_density / below_plate;
  summary["coordination_number"] = bodies > 0.0 ? 2.0 * contacts_after_loading / bodies : 0.0;
  summary["escaped_particles"] =
      static_cast<std::int64_t>(std::ceil((max_spheres - final_in_box) / static_cast<double>(deck.spheres_per_body)));
  summary["loading_converged"] = log.loading_converged;
  summary["mean_diameter"] = D;
  summary["plate_z_after_loading"] = plate_after_loading;
  summary["reequilibration_plate_change"] = 0.0;  // a LIGGGHTS run always makes its own packing
  summary["stages"] = stages;
  if (window_records > 0) {
    const double n = static_cast<double>(window_records);
    summary["checks"] = {{"plate_force_mean", plate_force_sum / n},
                         {"plate_force_error", std::abs(plate_force_sum / n - plate_load) / plate_load},
                         {"lower_box_force_x_mean", lower_sum / n},
                         {"shear_balance_error", std::abs(shear_sum + lower_sum) / std::abs(shear_sum)}};
  }
  return summary;
}

}  // namespace shearbox::liggghts
