#include "scene/engine_state_json.h"

#include <string>
#include <type_traits>
#include <vector>

namespace shearbox::scene {
namespace {

template <class T>
Json arrays_json(const std::vector<NamedArray<T>>& arrays) {
  Json json = Json::object();
  for (const auto& array : arrays) json[array.name] = array.values;
  return json;
}

// Each member of `object` a flat array of numbers (integers only when `T` is std::int64_t). Read
// directly from the JSON, not through one reader per element: a state holds millions of numbers.
template <class T>
std::vector<NamedArray<T>> read_arrays(const ValueReader& object) {
  std::vector<NamedArray<T>> arrays;
  ObjectReader reader(object);
  for (auto& [name, value] : reader.members()) {
    const Json& json = *value.json();
    if (!json.is_array()) {
      value.fail("must be an array of numbers");
      continue;
    }
    NamedArray<T> array{name, {}};
    array.values.reserve(json.size());
    for (std::size_t i = 0; i < json.size(); ++i) {
      const Json& element = json[i];
      const bool fits = std::is_same_v<T, std::int64_t> ? element.is_number_integer() : element.is_number();
      if (!fits) {
        value.fail("element " + std::to_string(i) + " must be " +
                   (std::is_same_v<T, std::int64_t> ? "an integer" : "a number") + " (got " + quote_value(element) + ")");
        break;
      }
      array.values.push_back(element.get<T>());
    }
    arrays.push_back(std::move(array));
  }
  return arrays;
}

}  // namespace

Json engine_state_json(const EngineState& state) {
  return Json{{"engine", state.engine},
              {"version", state.version},
              {"reals", arrays_json(state.reals)},
              {"integers", arrays_json(state.integers)}};
}

EngineState read_engine_state(const ValueReader& value) {
  ObjectReader reader(value);
  EngineState state;
  if (auto engine = reader.required("engine").string()) state.engine = *engine;
  if (auto version = reader.required("version").integer(1)) state.version = *version;
  state.reals = read_arrays<double>(reader.required("reals"));
  state.integers = read_arrays<std::int64_t>(reader.required("integers"));
  return state;
}

}  // namespace shearbox::scene
