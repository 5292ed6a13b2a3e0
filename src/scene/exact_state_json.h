// The JSON form of an engine's exact state (ExactEngineState), shared by the state files of
// --save-state and the checkpoints of --checkpoint-every. Doubles print in their shortest
// round-trip form, so a state read back is the state written, bit for bit.
#pragma once

#include <cstddef>

#include "scene/json_reader.h"
#include "scene/packing_state.h"

namespace shearbox::scene {

Json exact_state_json(const ExactEngineState& state);
// Records an issue at the offending pointer (a per-body list of another length than
// `body_count`, a missing key...) in the reader's issue list.
ExactEngineState read_exact_state(const ValueReader& value, std::size_t body_count);

}  // namespace shearbox::scene
