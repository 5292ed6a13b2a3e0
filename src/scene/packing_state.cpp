#include "scene/packing_state.h"

#include "scene/content_hash.h"
#include "scene/engine_state_json.h"
#include "scene/json_reader.h"
#include "scene/scene_reader.h"
#include "scene/scene_parser.h"
#include "scene/scene_writer.h"

namespace shearbox::scene {
namespace {

constexpr const char* kFormat = "shearbox-state";
// 2: the engine's state is its own versioned blob (engine_state.h) with the walls and the size
// scale in it; version 1 files are refused (their engine state was the DEM's fixed layout).
constexpr std::int64_t kVersion = 2;

}  // namespace

std::string packing_identity(const SceneSpec& scene) {
  const Json printed = Json::parse(print_scene(scene));
  ContentHash hash;
  for (const char* key : {"particles", "clump_templates", "shear_box"})
    hash.add(key).add(printed.contains(key) ? printed[key].dump() : std::string("null"));
  return hash.hex();
}

void check_packing_identity(const PackingState& state, const SceneSpec& scene, const std::string& path) {
  const std::string expected = packing_identity(scene);
  if (state.packing_identity.empty() || state.packing_identity == expected) return;
  throw SceneError(std::vector<SceneIssue>{
      {"/packing_identity",
       "the state file " + path + " holds a packing of another scene (" + std::to_string(state.bodies.size()) +
           " bodies; its particles, clump templates or shear box differ: packing identity " + state.packing_identity +
           ", this scene's " + expected + "); shear it with the scene that made it"}});
}

std::string print_packing_state(const PackingState& state) {
  Json bodies = Json::array();
  for (const auto& body : state.bodies) bodies.push_back(body_json(body));
  Json json{{"format", kFormat},
            {"version", kVersion},
            {"scene_hash", state.scene_hash},
            {"packing_identity", state.packing_identity},
            {"plate", Json{{"z", state.plate_z}, {"velocity", state.plate_velocity}}},
            {"bodies", bodies}};
  if (state.engine) json["engine"] = engine_state_json(*state.engine);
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
    if (auto identity = root.optional("packing_identity").string()) state.packing_identity = *identity;
    {
      ObjectReader plate(root.required("plate"));
      if (auto z = plate.required("z").number()) state.plate_z = *z;
      if (auto velocity = plate.required("velocity").number()) state.plate_velocity = *velocity;
    }
    for (const ValueReader& element : root.required("bodies").elements()) state.bodies.push_back(read_body(element));
    const ValueReader engine = root.optional("engine");
    if (engine.present()) state.engine = read_engine_state(engine);
  }
  if (!issues.empty()) throw SceneError(issues.issues());
  return state;
}

PackingState load_packing_state(const std::string& path) {
  return parse_packing_state(read_text_file(path, "state file"));
}

}  // namespace shearbox::scene
