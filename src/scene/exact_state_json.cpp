#include "scene/exact_state_json.h"

#include <optional>
#include <string>
#include <vector>

namespace shearbox::scene {
namespace {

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

}  // namespace

Json exact_state_json(const ExactEngineState& e) {
  Json springs = Json::array();
  for (const auto& s : e.springs)
    springs.push_back(Json{{"sphere", s.sphere}, {"other", s.other}, {"with_wall", s.with_wall}, {"spring", s.spring}});
  Json json{{"backend", e.backend},   {"time", e.time},         {"steps", e.steps},
             {"position", e.position}, {"orientation", e.orientation}, {"velocity", e.velocity},
             {"angular_velocity", e.angular_velocity}, {"force", e.force}, {"torque", e.torque},
             {"springs", springs}};
  if (const auto& build = e.neighbour_build)
    json["neighbour_build"] = Json{{"size_scale", build->size_scale},
                                   {"sphere_position", build->sphere_position},
                                   {"wall_point", build->wall_point},
                                   {"builds", build->builds}};
  return json;
}

ExactEngineState read_exact_state(const ValueReader& value, std::size_t body_count) {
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
  const ValueReader build_value = reader.optional("neighbour_build");
  if (build_value.present()) {
    ObjectReader build_reader(build_value);
    ExactEngineState::NeighbourBuild build;
    if (auto scale = build_reader.required("size_scale").number(greater_than(0.0))) build.size_scale = *scale;
    const auto vec3 = [](const ValueReader& v) { return v.vec3(); };
    build.sphere_position = read_rows<Vec3>(build_reader.required("sphere_position"), vec3);
    build.wall_point = read_rows<Vec3>(build_reader.required("wall_point"), vec3);
    if (auto builds = build_reader.required("builds").integer(0)) build.builds = *builds;
    e.neighbour_build = build;
  }
  return e;
}

}  // namespace shearbox::scene
