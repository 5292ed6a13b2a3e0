// The JSON form of an engine's state blob (engine_state.h), shared by the state files of
// --save-state and the checkpoints of --checkpoint-every:
//   {"engine": "dem", "version": 1, "reals": {"position": [...], ...}, "integers": {...}}
// Doubles print in their shortest round-trip form, so a state read back is the state written,
// bit for bit. What the fields mean is the engine's business; it checks them when it restores.
#pragma once

#include "scene/engine_state.h"
#include "scene/json_reader.h"

namespace shearbox::scene {

Json engine_state_json(const EngineState& state);
// Records an issue at the offending pointer (a missing key, a non-number, a real in an integer
// field) in the reader's issue list.
EngineState read_engine_state(const ValueReader& value);

}  // namespace shearbox::scene
