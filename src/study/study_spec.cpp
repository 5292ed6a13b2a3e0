#include "study/study_spec.h"

#include <algorithm>
#include <fmt/format.h>

namespace shearbox::study {
namespace {

using scene::Json;
using scene::ObjectReader;
using scene::ValueReader;

// "/a/b~1c" -> "b/c": the last reference token, unescaped (RFC 6901).
std::string last_token(const std::string& pointer) {
  // JSON pointer unescaping (RFC 6901: ~1 is '/', ~0 is '~'), copied character by character
  // (std::string::replace draws a false g++ 12 -Wrestrict warning here).
  const std::string escaped = pointer.substr(pointer.rfind('/') + 1);
  std::string token;
  for (std::size_t at = 0; at < escaped.size(); ++at) {
    if (escaped[at] == '~' && at + 1 < escaped.size() && (escaped[at + 1] == '0' || escaped[at + 1] == '1')) {
      token.push_back(escaped[at + 1] == '1' ? '/' : '~');
      ++at;
    } else {
      token.push_back(escaped[at]);
    }
  }
  return token;
}

// A scene override's pointer: "/..." and not the seed, which the packings own.
bool check_pointer(const ValueReader& value, const std::string& pointer) {
  if (pointer.empty() || pointer.front() != '/') {
    value.fail("must be keyed by a JSON pointer starting with '/' (got \"" + pointer + "\")");
    return false;
  }
  if (pointer == "/seed") {
    value.fail("/seed is set by \"packings\" and \"first_seed\"");
    return false;
  }
  return true;
}

// {"/pointer": value, ...}: the overrides of one point, or the common "set".
std::vector<std::pair<std::string, Json>> read_values(const ValueReader& value) {
  std::vector<std::pair<std::string, Json>> values;
  ObjectReader object(value);
  for (auto& [pointer, member] : object.members())
    if (check_pointer(member, pointer)) values.emplace_back(pointer, *member.json());
  return values;
}

// {"/a": [1, 2], "/b": [3, 4]} -> (1, 3), (1, 4), (2, 3), (2, 4): the last axis varies fastest.
std::vector<StudyPoint> read_product(const ValueReader& value) {
  std::vector<StudyPoint> points(1);
  ObjectReader object(value);
  for (auto& [pointer, axis] : object.members()) {
    if (!check_pointer(axis, pointer)) continue;
    const std::vector<ValueReader> levels = axis.elements();
    if (axis.json()->is_array() && levels.empty()) axis.fail("must list at least one value");
    if (levels.empty()) continue;
    std::vector<StudyPoint> product;
    for (const StudyPoint& point : points)
      for (const ValueReader& level : levels) {
        StudyPoint extended = point;
        extended.values.emplace_back(pointer, *level.json());
        product.push_back(std::move(extended));
      }
    points = std::move(product);
  }
  return points;
}

std::vector<StudyPoint> read_points(const ValueReader& value) {
  if (!value.present()) return {StudyPoint{}};
  if (value.json()->is_object()) return read_product(value);
  std::vector<StudyPoint> points;
  for (const ValueReader& element : value.elements()) points.push_back(StudyPoint{read_values(element)});
  if (value.json()->is_array() && points.empty()) value.fail("must list at least one point");
  return points;
}

}  // namespace

std::string StudyPoint::label() const {
  std::string text;
  for (const auto& [pointer, value] : values) {
    if (!text.empty()) text += ' ';
    text += last_token(pointer) + "=" + (value.is_string() ? value.get<std::string>() : value.dump());
  }
  return text.empty() ? "base" : text;
}

const scene::Json* StudyPoint::find(const std::string& pointer) const {
  for (const auto& [key, value] : values)
    if (key == pointer) return &value;
  return nullptr;
}

StudySpec parse_study(const std::string& json_text, const std::filesystem::path& study_path) {
  const Json document = scene::parse_json_document(json_text);
  scene::IssueList issues;
  StudySpec study;
  study.study_path = study_path;
  {
    ObjectReader root(ValueReader(&document, "", issues));
    if (const auto scene = root.required("scene").string())
      study.scene_path = (study_path.parent_path() / *scene).lexically_normal();
    study.points = read_points(root.optional("overrides"));
    study.common = read_values(root.optional("set"));
    if (const auto packings = root.optional("packings").integer(3)) study.packings = static_cast<int>(*packings);
    if (const auto seed = root.optional("first_seed").unsigned_integer()) study.first_seed = *seed;
    if (const auto backend = root.optional("backend").string()) study.backend = *backend;
    for (const ValueReader& argument : root.optional("run_arguments").elements())
      if (const auto text = argument.string()) study.run_arguments.push_back(*text);
    const ValueReader summary_axis = root.optional("summary_axis");
    const ValueReader summary_curves = root.optional("summary_curves");
    if (const auto log_x = root.optional("summary_log_x").boolean()) study.summary_log_x = *log_x;
    if (const auto fit = root.optional("mohr_coulomb").boolean()) study.mohr_coulomb = *fit;

    for (const StudyPoint& point : study.points)
      for (const auto& [pointer, value] : point.values)
        if (std::find(study.axes.begin(), study.axes.end(), pointer) == study.axes.end()) study.axes.push_back(pointer);
    if (const auto axis = summary_axis.string()) {
      if (std::find(study.axes.begin(), study.axes.end(), *axis) == study.axes.end())
        summary_axis.fail("must be one of the pointers in \"overrides\" (got \"" + *axis + "\")");
      study.summary_axis = *axis;
    } else if (!study.axes.empty()) {
      study.summary_axis = study.axes.front();
    }
    if (summary_curves.present()) {
      for (const ValueReader& axis : summary_curves.elements())
        if (const auto pointer = axis.string()) {
          if (std::find(study.axes.begin(), study.axes.end(), *pointer) == study.axes.end())
            axis.fail("must be one of the pointers in \"overrides\" (got \"" + *pointer + "\")");
          study.summary_curves.push_back(*pointer);
        }
    } else {
      for (const auto& axis : study.axes)
        if (axis != study.summary_axis) study.summary_curves.push_back(axis);
    }
  }
  if (!issues.empty()) throw scene::SceneError(issues.issues());
  return study;
}

StudySpec load_study(const std::filesystem::path& study_path) {
  return parse_study(scene::read_text_file(study_path.string(), "study file"), study_path);
}

std::vector<StudyMember> expand_members(const StudySpec& study) {
  std::vector<StudyMember> members;
  for (std::size_t p = 0; p < study.points.size(); ++p)
    for (int k = 0; k < study.packings; ++k) {
      StudyMember member;
      member.point = p;
      member.seed = study.first_seed + static_cast<std::uint64_t>(k);
      member.name = fmt::format("p{:02}_seed{}", p, member.seed);
      for (const auto& [pointer, value] : study.common) member.set_arguments.push_back(pointer + "=" + value.dump());
      for (const auto& [pointer, value] : study.points[p].values)
        member.set_arguments.push_back(pointer + "=" + value.dump());
      member.set_arguments.push_back(fmt::format("/seed={}", member.seed));
      members.push_back(std::move(member));
    }
  return members;
}

}  // namespace shearbox::study
