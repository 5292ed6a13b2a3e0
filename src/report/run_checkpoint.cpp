#include "report/run_checkpoint.h"

#include <fmt/format.h>

#include <array>
#include <optional>
#include <cstdint>
#include <stdexcept>
#include <type_traits>

#include "scene/content_hash.h"
#include "scene/engine_state_json.h"
#include "scene/json_reader.h"

namespace shearbox::report {
namespace {

using scene::Json;
using scene::ObjectReader;
using scene::quote_value;
using scene::ValueReader;

constexpr const char* kFormat = "shearbox-checkpoint";
// 2: "checksum", and each output file's "hash" beside its "bytes". 3: the engine's state is its
// own versioned blob (scene/engine_state.h) with the walls and the size scale in it, so
// "wall_points" and the progress's "size_scale" are gone; version 2 files are refused. 4: the
// result's "plate_force_after_growth" and "plate_rise_in_loading", the progress's
// "loading_lowest_plate_z"; version 3 files are refused.
constexpr std::int64_t kVersion = 4;

// Every scalar field of the progress once, named as in the file: printing and reading both go
// through this list, so the two cannot drift apart. `Progress` is const for printing.
template <class Progress, class Visit>
void visit_progress(Progress& p, Visit&& visit) {
  visit("stage_step", p.stage_step);
  visit("stage_start_steps", p.stage_start_steps);
  visit("stage_wall_time_s", p.stage_wall_time_s);
  visit("stage_max_overlap", p.stage_max_overlap);
  visit("load", p.load);
  visit("plate_velocity", p.plate_velocity);
  visit("plate_free", p.plate_free);
  visit("plate_z_before_reequilibration", p.plate_z_before_reequilibration);
  visit("loading_lowest_plate_z", p.loading_lowest_plate_z);
  visit("shear_steps", p.shear_steps);
  visit("last_kinetic_energy", p.last_kinetic_energy);
  visit("plate_z_at_shear_start", p.plate_z_at_shear_start);
  visit("window_mu_sum", p.window_mu_sum);
  visit("window_plate_force_sum", p.window_plate_force_sum);
  visit("window_shear_sum", p.window_shear_sum);
  visit("window_lower_sum", p.window_lower_sum);
  visit("window_steps", p.window_steps);
  visit("window_plate_load_sum", p.window_plate_load_sum);
}

template <class Sums, class Visit>
void visit_sums(Sums& s, Visit&& visit) {
  visit("steps", s.steps);
  visit("normal_force", s.normal_force);
  visit("shear_force", s.shear_force);
  visit("shear_force_parts", s.shear_force_parts);
  visit("plate_force_z", s.plate_force_z);
  visit("bottom_force_z", s.bottom_force_z);
  visit("lower_box_force_x", s.lower_box_force_x);
  visit("max_overlap_ratio", s.max_overlap_ratio);
}

template <class Fabric, class Visit>
void visit_fabric(Fabric& f, Visit&& visit) {
  visit("contacts", f.contacts);
  visit("coordination", f.coordination);
  visit("tensor", f.tensor);
  visit("anisotropy", f.anisotropy);
  visit("principal_direction", f.principal_direction);
  visit("principal_value", f.principal_value);
}

// The figures a run has once some stages are done (the rest are set at the end of shear).
template <class Result, class Visit>
void visit_result(Result& r, Visit&& visit) {
  visit("loading_converged", r.loading_converged);
  visit("plate_z_after_loading", r.plate_z_after_loading);
  visit("plate_force_after_growth", r.plate_force_after_growth);
  visit("plate_rise_in_loading", r.plate_rise_in_loading);
  visit("packing_fraction", r.packing_fraction);
  visit("coordination_number", r.coordination_number);
  visit("mu_b_peak", r.mu_b_peak);
  visit("x_star_at_peak", r.x_star_at_peak);
  visit("reequilibration_plate_change", r.reequilibration_plate_change);
  visit("fabric_after_loading", r.fabric_after_loading);
  visit("fabric_at_peak", r.fabric_at_peak);
  visit("kinetic_energy_after_loading", r.kinetic_energy_after_loading);
  visit("shear_path", r.shear_path);
}


template <class Figures, class Visit>
void visit_stage(Figures& f, Visit&& visit) {
  visit("steps", f.steps);
  visit("wall_time_s", f.wall_time_s);
  visit("end_time", f.end_time);
  visit("max_overlap_ratio", f.max_overlap_ratio);
  visit("overlap_ratio_p99", f.overlap_ratio_p99);
}

// Printing: each field becomes a member of `json`.
struct Printer {
  Json& json;
  template <class T>
  void operator()(const char* key, const T& value) const {
    json[key] = value;
  }
  void operator()(const char* key, const protocol::FabricFigures& fabric) const {
    Json object;
    visit_fabric(fabric, Printer{object});
    json[key] = object;
  }
  // One [x, dz, sigma, tau] per point.
  void operator()(const char* key, const std::vector<protocol::ShearPathPoint>& path) const {
    Json points = Json::array();
    for (const auto& p : path) points.push_back(Json::array({p.shear_displacement, p.dilation, p.sigma, p.tau}));
    json[key] = points;
  }
};

// Reading: each field is required and read with its type's reader.
struct Reader {
  ObjectReader& object;
  void operator()(const char* key, double& value) const {
    if (auto number = object.required(key).number()) value = *number;
  }
  void operator()(const char* key, std::int64_t& value) const {
    if (auto number = object.required(key).integer(0)) value = *number;
  }
  void operator()(const char* key, bool& value) const {
    if (auto flag = object.required(key).boolean()) value = *flag;
  }
  template <std::size_t N>
  void operator()(const char* key, std::array<double, N>& value) const {
    if (auto numbers = object.required(key).numbers(N))
      for (std::size_t i = 0; i < N; ++i) value[i] = (*numbers)[i];
  }
  void operator()(const char* key, protocol::FabricFigures& fabric) const {
    ObjectReader member(object.required(key));
    visit_fabric(fabric, Reader{member});
  }
  void operator()(const char* key, std::vector<protocol::ShearPathPoint>& path) const {
    path.clear();
    for (const ValueReader& point : object.required(key).elements())
      if (auto n = point.numbers(4)) path.push_back({(*n)[0], (*n)[1], (*n)[2], (*n)[3]});
  }
};

Json progress_json(const protocol::DirectShearProgress& p) {
  Json json;
  json["stage"] = protocol::stage_name(p.stage);
  visit_progress(p, Printer{json});
  Json sums;
  visit_sums(p.sums, Printer{sums});
  json["record_interval"] = sums;
  Json overlaps;
  overlaps["samples"] = p.overlaps.samples();
  overlaps["max_ratio"] = p.overlaps.max_ratio();
  overlaps["bins"] = p.overlaps.nonempty_bins();
  json["overlaps"] = overlaps;
  Json result;
  visit_result(p.result, Printer{result});
  Json stages = Json::array();
  for (const auto& figures : p.result.stages) {
    Json stage;
    visit_stage(figures, Printer{stage});
    stages.push_back(stage);
  }
  result["stages"] = stages;
  json["result"] = result;
  return json;
}

void read_progress(const ValueReader& value, protocol::DirectShearProgress& p) {
  ObjectReader object(value);
  static constexpr std::pair<std::string_view, protocol::ShearStage> kStages[] = {
      {"growth", protocol::ShearStage::growth},
      {"loading", protocol::ShearStage::loading},
      {"shear", protocol::ShearStage::shear}};
  if (auto stage = object.required("stage").choice<protocol::ShearStage>(kStages)) p.stage = *stage;
  visit_progress(p, Reader{object});
  {
    ObjectReader sums(object.required("record_interval"));
    visit_sums(p.sums, Reader{sums});
  }
  {
    ObjectReader overlaps(object.required("overlaps"));
    std::int64_t samples = 0;
    double max_ratio = 0.0;
    if (auto number = overlaps.required("samples").integer(0)) samples = *number;
    if (auto number = overlaps.required("max_ratio").number()) max_ratio = *number;
    std::vector<std::array<std::int64_t, 2>> bins;
    for (const ValueReader& element : overlaps.required("bins").elements()) {
      const auto pair = element.numbers(2, scene::at_least(0.0));
      if (pair) bins.push_back({static_cast<std::int64_t>((*pair)[0]), static_cast<std::int64_t>((*pair)[1])});
    }
    const ValueReader bins_value = overlaps.optional("bins");
    try {
      p.overlaps = protocol::OverlapStatistics::from_bins(bins, samples, max_ratio);
    } catch (const std::invalid_argument& error) {
      bins_value.fail(error.what());
    }
  }
  ObjectReader result(object.required("result"));
  visit_result(p.result, Reader{result});
  const ValueReader stages = result.required("stages");
  const std::vector<ValueReader> elements = stages.elements();
  if (stages.present() && elements.size() != p.result.stages.size())
    stages.fail("must have one entry per stage (3, got " + std::to_string(elements.size()) + ")");
  for (std::size_t i = 0; i < std::min(elements.size(), p.result.stages.size()); ++i) {
    ObjectReader stage(elements[i]);
    visit_stage(p.result.stages[i], Reader{stage});
  }
}

// The checksum of a checkpoint: the ContentHash of its compact JSON text without the "checksum"
// member. Reading back and dumping again gives the same text (numbers print round-trip exact,
// keys keep their order), so any changed value, key or count changes it.
std::string checksum_of(Json document) {
  document.erase("checksum");
  return scene::ContentHash().add(document.dump()).hex();
}

std::optional<std::uint64_t> parse_hash(const ValueReader& value) {
  const auto text = value.string();
  if (!text) return std::nullopt;
  if (text->size() != 16 || text->find_first_not_of("0123456789abcdef") != std::string::npos) {
    value.fail("must be 16 hexadecimal digits (got " + quote_value(*value.json()) + ")");
    return std::nullopt;
  }
  return std::stoull(*text, nullptr, 16);
}

}  // namespace

std::string print_run_checkpoint(const RunCheckpoint& c) {
  Json files = Json::object();
  for (const auto& file : c.outputs.files)
    files[file.name] = Json{{"bytes", file.bytes}, {"hash", fmt::format("{:016x}", file.hash)}};
  Json json{{"format", kFormat},
            {"version", kVersion},
            {"scene_hash", c.scene_hash},
            {"backend", c.backend},
            {"from_state", c.from_state},
            {"outputs", Json{{"records", c.outputs.records}, {"file_bytes", files}}},
            {"progress", progress_json(c.shear.progress)},
            {"engine", scene::engine_state_json(c.shear.engine)}};
  json["checksum"] = checksum_of(json);
  return json.dump() + "\n";  // compact: 1e5 bodies take about 25 MB
}

RunCheckpoint parse_run_checkpoint(const std::string& json_text) {
  const Json document = scene::parse_json_document(json_text);
  scene::IssueList issues;
  RunCheckpoint c;
  {
    ObjectReader root(ValueReader(&document, "", issues));
    scene::read_file_format(root, kFormat, kVersion);
    if (auto hash = root.required("scene_hash").string()) c.scene_hash = *hash;
    if (auto backend = root.required("backend").string()) c.backend = *backend;
    if (auto from_state = root.required("from_state").boolean()) c.from_state = *from_state;
    {
      ObjectReader outputs(root.required("outputs"));
      if (auto records = outputs.required("records").integer(0)) c.outputs.records = *records;
      ObjectReader files(outputs.required("file_bytes"));
      for (auto& [name, value] : files.members()) {
        ObjectReader file(value);
        const auto bytes = file.required("bytes").integer(0);
        const auto hash = parse_hash(file.required("hash"));
        if (bytes && hash) c.outputs.files.push_back({name, static_cast<std::uintmax_t>(*bytes), *hash});
      }
    }
    read_progress(root.required("progress"), c.shear.progress);
    c.shear.engine = scene::read_engine_state(root.required("engine"));
    // Last: a file whose fields all read may still have a changed digit.
    const ValueReader checksum = root.required("checksum");
    if (auto stored = checksum.string(); stored && issues.empty() && *stored != checksum_of(document))
      checksum.fail("does not match the content (" + checksum_of(document) +
                    "): the checkpoint was changed or corrupted after it was written; pass --force to start afresh");
  }
  if (!issues.empty()) throw scene::SceneError(issues.issues());
  return c;
}

}  // namespace shearbox::report
