// An engine's complete state as one opaque, versioned blob (MuJoCo's mj_getState, Jolt's
// SaveState): the engine writes it (Engine::save_state) and only an engine of the same name and
// format version reads it back (Engine::restore_state). The protocol, the state files and the
// checkpoints carry it without looking inside. The engine's fields are named flat arrays, so a
// file stays readable and a restore checks every field by its name and length (each engine's
// field list, e.g. dem/dem_state.cpp, says what they hold).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace shearbox::scene {

template <class T>
struct NamedArray {
  std::string name;
  std::vector<T> values;
  bool operator==(const NamedArray&) const = default;
};

struct EngineState {
  std::string engine;        // the engine that wrote it (Engine::backend_name: "dem", "bullet")
  std::int64_t version = 0;  // of that engine's state format
  std::vector<NamedArray<double>> reals;             // in the engine's order
  std::vector<NamedArray<std::int64_t>> integers;    // in the engine's order
  bool operator==(const EngineState&) const = default;
};

}  // namespace shearbox::scene
