// What a protocol tells the outside world while it runs: records at the output interval. The
// writers of src/report implement it; the protocol does not know about files.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "core/engine.h"

namespace shearbox::protocol {

// One row of series.csv (direct_shear): forces averaged over the record interval.
struct ShearSeriesRecord {
  double time = 0.0;                // s
  const char* stage = "";
  double shear_displacement = 0.0;  // m
  double x_star = 0.0;
  double plate_z = 0.0;             // m
  double z_star = 0.0;
  double normal_force = 0.0;        // F_N, N
  double shear_force = 0.0;         // F_S, N
  double mu_b = 0.0;
  std::int64_t contacts = 0;
  double max_overlap_ratio = 0.0;   // largest over the interval
  double kinetic_energy = 0.0;      // J
  // Parts of F_S: upper x- wall, upper x+ wall, both upper y walls, plate, upper flange.
  std::array<double, 5> shear_force_parts{};
  double plate_force_z = 0.0;       // N, particles on the plate
  double bottom_force_z = 0.0;      // N, particles on the bottom
  double lower_box_force_x = 0.0;   // N, particles on the lower box and its flange
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  // Polled after every step: true stops the run cleanly (an interrupt), with what was measured.
  virtual bool stop_requested() const { return false; }
  // The engine's state at an output time (also at the start and at the end).
  virtual void record(const Engine& engine) = 0;
  // Progress of the current stage: fraction done in [0, 1].
  virtual void progress(const std::string& stage, double fraction_done, const Engine& engine) = 0;
  // A row of the direct-shear series.
  virtual void series(const ShearSeriesRecord& record) = 0;
};

}  // namespace shearbox::protocol
