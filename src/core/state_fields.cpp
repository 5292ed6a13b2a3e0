#include "core/state_fields.h"

#include <algorithm>
#include <stdexcept>
#include <type_traits>

namespace shearbox::core {

StateWriter::StateWriter(scene::EngineState& state, std::string engine, std::int64_t version) : state_(state) {
  state_ = scene::EngineState{std::move(engine), version, {}, {}};
}

void StateWriter::operator()(const char* name, const std::int64_t& value, FieldLength) {
  state_.integers.push_back({name, {value}});
}
void StateWriter::operator()(const char* name, const double& value, FieldLength) {
  state_.reals.push_back({name, {value}});
}
void StateWriter::operator()(const char* name, const std::vector<double>& values, FieldLength) {
  state_.reals.push_back({name, values});
}
void StateWriter::operator()(const char* name, const std::vector<std::int32_t>& values, FieldLength) {
  state_.integers.push_back({name, std::vector<std::int64_t>(values.begin(), values.end())});
}
void StateWriter::operator()(const char* name, const std::vector<Eigen::Vector3d>& values, FieldLength) {
  std::vector<double> flat;
  flat.reserve(3 * values.size());
  for (const auto& v : values) flat.insert(flat.end(), {v.x(), v.y(), v.z()});
  state_.reals.push_back({name, std::move(flat)});
}
void StateWriter::operator()(const char* name, const std::vector<Eigen::Quaterniond>& values, FieldLength) {
  std::vector<double> flat;
  flat.reserve(4 * values.size());
  for (const auto& q : values) flat.insert(flat.end(), {q.w(), q.x(), q.y(), q.z()});
  state_.reals.push_back({name, std::move(flat)});
}

StateReader::StateReader(const scene::EngineState& state, const std::string& engine, std::int64_t version)
    : state_(state) {
  if (state.engine != engine)
    throw std::invalid_argument("engine state: written by the '" + state.engine + "' engine, not by this one ('" +
                                engine + "')");
  if (state.version != version)
    throw std::invalid_argument("engine state: version " + std::to_string(state.version) + " of the '" + engine +
                                "' engine's state, this shearbox reads version " + std::to_string(version) +
                                " only (make the state file or checkpoint again with this shearbox)");
}

void StateReader::refuse(const std::string& reason) const {
  throw std::invalid_argument("engine state ('" + state_.engine + "', version " + std::to_string(state_.version) +
                              "): " + reason);
}

template <class T>
const std::vector<T>& StateReader::find(const std::vector<scene::NamedArray<T>>& arrays, const char* name,
                                        std::size_t width, std::size_t& count, FieldLength length) {
  const auto it = std::find_if(arrays.begin(), arrays.end(), [&](const auto& a) { return a.name == name; });
  if (it == arrays.end())
    refuse(std::string("field '") + name + "' is missing (" +
           (std::is_same_v<T, std::int64_t> ? "integers" : "reals") + ")");
  read_.emplace_back(name);
  const std::size_t size = it->values.size();
  if (length == FieldLength::any ? size % width != 0 : size != width * count)
    refuse(std::string("field '") + name + "' has " + std::to_string(size) + " values, this engine needs " +
           (length == FieldLength::any ? "a multiple of " + std::to_string(width)
                                       : std::to_string(width * count) + " (" + std::to_string(count) + " x " +
                                             std::to_string(width) + ": the state is of another world)"));
  count = size / width;
  return it->values;
}

void StateReader::operator()(const char* name, std::int64_t& value, FieldLength) {
  std::size_t count = 1;
  value = find(state_.integers, name, 1, count, FieldLength::as_held)[0];
}
void StateReader::operator()(const char* name, double& value, FieldLength) {
  std::size_t count = 1;
  value = find(state_.reals, name, 1, count, FieldLength::as_held)[0];
}
void StateReader::operator()(const char* name, std::vector<double>& values, FieldLength length) {
  std::size_t count = values.size();
  values = find(state_.reals, name, 1, count, length);
}
void StateReader::operator()(const char* name, std::vector<std::int32_t>& values, FieldLength length) {
  std::size_t count = values.size();
  const std::vector<std::int64_t>& flat = find(state_.integers, name, 1, count, length);
  values.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    if (flat[i] < INT32_MIN || flat[i] > INT32_MAX) refuse(std::string("field '") + name + "' holds an index beyond 32 bits");
    values[i] = static_cast<std::int32_t>(flat[i]);
  }
}
void StateReader::operator()(const char* name, std::vector<Eigen::Vector3d>& values, FieldLength length) {
  std::size_t count = values.size();
  const std::vector<double>& flat = find(state_.reals, name, 3, count, length);
  values.resize(count);
  for (std::size_t i = 0; i < count; ++i) values[i] = Eigen::Vector3d(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
}
void StateReader::operator()(const char* name, std::vector<Eigen::Quaterniond>& values, FieldLength length) {
  std::size_t count = values.size();
  const std::vector<double>& flat = find(state_.reals, name, 4, count, length);
  values.resize(count);
  for (std::size_t i = 0; i < count; ++i)
    values[i] = Eigen::Quaterniond(flat[4 * i], flat[4 * i + 1], flat[4 * i + 2], flat[4 * i + 3]);
}

void StateReader::finish() const {
  auto known = [&](const std::string& name) { return std::find(read_.begin(), read_.end(), name) != read_.end(); };
  for (const auto& array : state_.reals)
    if (!known(array.name)) refuse("field '" + array.name + "' is not one of this engine's");
  for (const auto& array : state_.integers)
    if (!known(array.name)) refuse("field '" + array.name + "' is not one of this engine's");
}

}  // namespace shearbox::core
