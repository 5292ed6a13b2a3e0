// DIR/checkpoint.json: a direct-shear run stopped between two steps, to be continued with
// `shearbox run --resume` (README "Exit codes and outputs"). It holds the protocol's progress
// (stage, step, the record interval and averaging-window sums, the figures of the stages done,
// the overlap histogram), the engine's state blob (bodies, last forces, contact springs, walls,
// the size scale: Engine::save_state), and how far each output file had got. The particles are placed at random only
// before the first step, from the scene's seed, so there is no random state to keep.
#pragma once

#include <string>

#include "protocol/direct_shear.h"
#include "report/output_writer.h"

namespace shearbox::report {

struct RunCheckpoint {
  std::string scene_hash;   // of the scene that ran (scene::scene_hash)
  std::string backend;
  bool from_state = false;  // the run sheared a packing from a state file (--from-state)
  OutputMark outputs;
  protocol::DirectShearCheckpoint shear;
};

std::string print_run_checkpoint(const RunCheckpoint& checkpoint);
// Throws SceneError naming the pointer inside the file (malformed JSON: line and column).
RunCheckpoint parse_run_checkpoint(const std::string& json_text);

}  // namespace shearbox::report
