// Writing and reading an engine's state blob (scene/engine_state.h) through one field list.
// An engine lists every field of its state once, in a template that calls visit(name, field)
// for each (MuJoCo's mjxmacro.h); StateWriter turns the fields into the blob's named arrays and
// StateReader puts them back, so saving and restoring cannot drift apart. A field is a count or
// a real, or a vector of reals, integers, 3-vectors or quaternions (w, x, y, z), flattened.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "scene/engine_state.h"

namespace shearbox::core {

// How many elements a field read back may have.
enum class FieldLength {
  as_held,  // as many as the engine holds now (bodies, spheres, walls: fixed by the world)
  any       // any count (the contacts in force); the engine checks them against each other
};

class StateWriter {
 public:
  // Starts a blob of `engine`'s format `version`.
  StateWriter(scene::EngineState& state, std::string engine, std::int64_t version);

  void operator()(const char* name, const std::int64_t& value, FieldLength = FieldLength::as_held);
  void operator()(const char* name, const double& value, FieldLength = FieldLength::as_held);
  void operator()(const char* name, const std::vector<double>& values, FieldLength = FieldLength::as_held);
  void operator()(const char* name, const std::vector<std::int32_t>& values, FieldLength = FieldLength::as_held);
  void operator()(const char* name, const std::vector<Eigen::Vector3d>& values, FieldLength = FieldLength::as_held);
  void operator()(const char* name, const std::vector<Eigen::Quaterniond>& values, FieldLength = FieldLength::as_held);

 private:
  scene::EngineState& state_;
};

// Throws std::invalid_argument, naming the engine, the version and the field, for a blob of
// another engine or version, a field missing or of another length, and (finish) a field the
// engine does not know.
class StateReader {
 public:
  StateReader(const scene::EngineState& state, const std::string& engine, std::int64_t version);

  void operator()(const char* name, std::int64_t& value, FieldLength = FieldLength::as_held);
  void operator()(const char* name, double& value, FieldLength = FieldLength::as_held);
  void operator()(const char* name, std::vector<double>& values, FieldLength length = FieldLength::as_held);
  void operator()(const char* name, std::vector<std::int32_t>& values, FieldLength length = FieldLength::as_held);
  void operator()(const char* name, std::vector<Eigen::Vector3d>& values, FieldLength length = FieldLength::as_held);
  void operator()(const char* name, std::vector<Eigen::Quaterniond>& values, FieldLength length = FieldLength::as_held);

  // After the field list: refuses fields the list did not name (never silently dropped).
  void finish() const;

 private:
  // The named array, with `width` numbers an element and `count` elements (FieldLength::any:
  // any count, which is returned).
  template <class T>
  const std::vector<T>& find(const std::vector<scene::NamedArray<T>>& arrays, const char* name, std::size_t width,
                             std::size_t& count, FieldLength length);
  [[noreturn]] void refuse(const std::string& reason) const;

  const scene::EngineState& state_;
  std::vector<std::string> read_;  // the names the field list asked for
};

}  // namespace shearbox::core
