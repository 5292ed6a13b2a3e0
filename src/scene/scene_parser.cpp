// The entry points: JSON text (and --set overrides) -> validated, scaled SceneSpec.
#include "scene/scene_parser.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "scene/json_reader.h"
#include "scene/scene_reader.h"
#include "scene/scene_validation.h"
#include "scene/similarity.h"

namespace shearbox::scene {

namespace {

// RFC 6901 reference tokens of a pointer ("/a~1b/0" -> {"a/b", "0"}); nullopt if malformed.
std::optional<std::vector<std::string>> pointer_tokens(const std::string& pointer) {
  std::vector<std::string> tokens;
  for (std::size_t i = 0; i < pointer.size(); ++i) {
    const char c = pointer[i];
    if (c == '/') {
      tokens.emplace_back();
    } else if (c == '~') {
      if (i + 1 == pointer.size() || (pointer[i + 1] != '0' && pointer[i + 1] != '1')) return std::nullopt;
      tokens.back() += pointer[++i] == '0' ? '~' : '/';
    } else {
      tokens.back() += c;
    }
  }
  return tokens;
}

// An array index token ("0", "12"), or nullopt.
std::optional<std::size_t> array_index(const std::string& token) {
  if (token.empty() || token.size() > 9 || !std::all_of(token.begin(), token.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  return static_cast<std::size_t>(std::stoul(token));
}

// Sets the value an override names, creating missing object members along its pointer.
void apply_override(Json& document, const Override& override_value, IssueList& issues) {
  const auto fail = [&](const std::string& reason) {
    issues.add(override_value.pointer, "cannot apply --set: " + reason);
  };
  const auto tokens = pointer_tokens(override_value.pointer);
  if (!tokens || tokens->empty()) return fail("not a JSON pointer below the root");
  // The value is JSON if it parses as JSON, else a string.
  Json value = Json::parse(override_value.value, nullptr, false);
  if (value.is_discarded()) value = override_value.value;

  Json* node = &document;
  std::string reached;  // pointer of *node
  for (std::size_t i = 0; i < tokens->size(); ++i) {
    const std::string& token = (*tokens)[i];
    const bool last = i + 1 == tokens->size();
    if (node->is_null()) *node = Json::object();  // a member created on the way
    if (node->is_object()) {
      node = &(*node)[token];
    } else if (node->is_array()) {
      const auto index = token == "-" ? std::optional(node->size()) : array_index(token);
      if (!index || *index > node->size() || (*index == node->size() && !last))
        return fail((reached.empty() ? "the root" : reached) + " has no element \"" + token + "\"");
      if (*index == node->size()) node->push_back(nullptr);
      node = &(*node)[*index];
    } else {
      return fail((reached.empty() ? "the root" : reached) + " is not an object or an array");
    }
    reached = child_pointer(reached, token);
  }
  *node = std::move(value);
}

}  // namespace

Override parse_override(const std::string& text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0 || text[0] != '/')
    throw SceneError({SceneIssue{"", "--set \"" + text + "\": expected /json/pointer=value"}});
  return Override{text.substr(0, equals), text.substr(equals + 1)};
}

SceneSpec parse_scene(const std::string& json_text, const std::vector<Override>& overrides) {
  Json document = parse_json_document(json_text);
  IssueList issues;
  for (const auto& override_value : overrides) apply_override(document, override_value, issues);
  ScenePointers pointers;
  SceneSpec scene = read_scene(document, issues, pointers);
  validate_scene(scene, pointers, issues);
  if (!issues.empty()) throw SceneError(issues.issues());
  apply_similarity_scale(scene);
  return scene;
}

SceneSpec load_scene(const std::string& path, const std::vector<Override>& overrides) {
  return parse_scene(read_text_file(path, "scene file"), overrides);
}

}  // namespace shearbox::scene
