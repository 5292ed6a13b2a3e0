#include "scene/packing_state.h"

#include "scene/exact_state_json.h"
#include "scene/json_reader.h"
#include "scene/scene_reader.h"
#include "scene/scene_writer.h"

namespace shearbox::scene {
namespace {

constexpr const char* kFormat = "shearbox-state";
constexpr std::int64_t kVersion = 1;

}  // namespace

std::string print_packing_state(const PackingState& state) {
  Json bodies = Json::array();
  for (const auto& body : state.bodies) bodies.push_back(body_json(body));
  Json json{{"format", kFormat},
            {"version", kVersion},
            {"scene_hash", state.scene_hash},
            {"plate", Json{{"z", state.plate_z}, {"velocity", state.plate_velocity}}},
            {"bodies", bodies}};
  if (state.engine) json["engine"] = exact_state_json(*state.engine);
  return json.dump(1) + "\n";
}

PackingState parse_packing_state(const std::string& json_text) {
  const Json document = parse_json_document(json_text);
  IssueList issues;
  PackingState state;
  {
    ObjectReader root(ValueReader(&document, "", issues));
    read_file_format(root, kFormat, kVersion);
    if (auto hash = root.optional("scene_hash").string()) state.scene_hash = *hash;
    {
      ObjectReader plate(root.required("plate"));
      if (auto z = plate.required("z").number()) state.plate_z = *z;
      if (auto velocity = plate.required("velocity").number()) state.plate_velocity = *velocity;
    }
    for (const ValueReader& element : root.required("bodies").elements()) state.bodies.push_back(read_body(element));
    const ValueReader engine = root.optional("engine");
    if (engine.present()) state.engine = read_exact_state(engine, state.bodies.size());
  }
  if (!issues.empty()) throw SceneError(issues.issues());
  return state;
}

PackingState load_packing_state(const std::string& path) {
  return parse_packing_state(read_text_file(path, "state file"));
}

}  // namespace shearbox::scene
