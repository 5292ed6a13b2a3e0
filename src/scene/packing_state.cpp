#include "scene/packing_state.h"

#include "scene/json_reader.h"
#include "scene/scene_reader.h"
#include "scene/scene_writer.h"

namespace shearbox::scene {
namespace {

constexpr const char* kFormat = "shearbox-state";
constexpr std::int64_t kVersion = 1;

Json engine_json(const ExactEngineState& e) {
  Json springs = Json::array();
  for (const auto& s : e.springs)
    springs.push_back(Json{{"sphere", s.sphere}, {"other", s.other}, {"with_wall", s.with_wall}, {"spring", s.spring}});
  return Json{{"backend", e.backend},   {"time", e.time},         {"steps", e.steps},
              {"position", e.position}, {"orientation", e.orientation}, {"velocity", e.velocity},
              {"angular_velocity", e.angular_velocity}, {"force", e.force}, {"torque", e.torque},
              {"springs", springs}};
}

// A list of fixed-size number arrays, each element read with `read`.
template <typename T, typename Read>
std::vector<T> read_rows(const ValueReader& value, Read read) {
  std::vector<T> rows;
  for (const ValueReader& element : value.elements())
    if (auto row = read(element)) rows.push_back(*row);
  return rows;
}

std::optional<Quat> read_quat(const ValueReader& value) {
  const auto numbers = value.numbers(4);
  if (!numbers) return std::nullopt;
  return Quat{(*numbers)[0], (*numbers)[1], (*numbers)[2], (*numbers)[3]};
}

ExactEngineState read_engine(const ValueReader& value, std::size_t body_count) {
  ObjectReader reader(value);
  ExactEngineState e;
  if (auto backend = reader.required("backend").string()) e.backend = *backend;
  if (auto time = reader.required("time").number(at_least(0.0))) e.time = *time;
  if (auto steps = reader.required("steps").integer(0)) e.steps = *steps;
  auto vectors = [&](const char* key) {
    const ValueReader field = reader.required(key);
    auto rows = read_rows<Vec3>(field, [](const ValueReader& v) { return v.vec3(); });
    if (field.present() && rows.size() != body_count)
      field.fail("must have one entry per body (" + std::to_string(body_count) + ", got " + std::to_string(rows.size()) + ")");
    return rows;
  };
  e.position = vectors("position");
  const ValueReader orientation = reader.required("orientation");
  e.orientation = read_rows<Quat>(orientation, read_quat);
  if (orientation.present() && e.orientation.size() != body_count)
    orientation.fail("must have one entry per body (" + std::to_string(body_count) + ")");
  e.velocity = vectors("velocity");
  e.angular_velocity = vectors("angular_velocity");
  e.force = vectors("force");
  e.torque = vectors("torque");
  for (const ValueReader& element : reader.required("springs").elements()) {
    ObjectReader spring_reader(element);
    ExactEngineState::Spring spring;
    if (auto sphere = spring_reader.required("sphere").integer(0)) spring.sphere = *sphere;
    if (auto other = spring_reader.required("other").integer(0)) spring.other = *other;
    if (auto with_wall = spring_reader.required("with_wall").boolean()) spring.with_wall = *with_wall;
    if (auto vector = spring_reader.required("spring").vec3()) spring.spring = *vector;
    e.springs.push_back(spring);
  }
  return e;
}

}  // namespace

std::string print_packing_state(const PackingState& state) {
  Json bodies = Json::array();
  for (const auto& body : state.bodies) bodies.push_back(body_json(body));
  Json json{{"format", kFormat},
            {"version", kVersion},
            {"scene_hash", state.scene_hash},
            {"plate", Json{{"z", state.plate_z}, {"velocity", state.plate_velocity}}},
            {"bodies", bodies}};
  if (state.engine) json["engine"] = engine_json(*state.engine);
  return json.dump(1) + "\n";
}

PackingState parse_packing_state(const std::string& json_text) {
  const Json document = parse_json_document(json_text);
  IssueList issues;
  PackingState state;
  {
    ObjectReader root(ValueReader(&document, "", issues));
    const ValueReader format = root.required("format");
    if (auto text = format.string(); text && *text != kFormat)
      format.fail(std::string("must be \"") + kFormat + "\" (got \"" + *text + "\")");
    const ValueReader version = root.required("version");
    if (auto number = version.integer(1); number && *number != kVersion)
      version.fail("must be " + std::to_string(kVersion) + " (got " + std::to_string(*number) + ")");
    if (auto hash = root.optional("scene_hash").string()) state.scene_hash = *hash;
    {
      ObjectReader plate(root.required("plate"));
      if (auto z = plate.required("z").number()) state.plate_z = *z;
      if (auto velocity = plate.required("velocity").number()) state.plate_velocity = *velocity;
    }
    for (const ValueReader& element : root.required("bodies").elements()) state.bodies.push_back(read_body(element));
    const ValueReader engine = root.optional("engine");
    if (engine.present()) state.engine = read_engine(engine, state.bodies.size());
  }
  if (!issues.empty()) throw SceneError(issues.issues());
  return state;
}

PackingState load_packing_state(const std::string& path) {
  return parse_packing_state(read_text_file(path, "state file"));
}

}  // namespace shearbox::scene
