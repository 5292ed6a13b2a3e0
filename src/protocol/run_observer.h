// What a protocol tells the outside world while it runs: records at the output interval. The
// writers of src/report implement it; the protocol does not know about files.
#pragma once

#include <string>

#include "protocol/engine.h"

namespace shearbox::protocol {

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  // The engine's state at an output time (also at the start and at the end).
  virtual void record(const Engine& engine) = 0;
  // Progress of the current stage: fraction done in [0, 1].
  virtual void progress(const std::string& stage, double fraction_done, const Engine& engine) = 0;
};

}  // namespace shearbox::protocol
