// Measurements any protocol takes of any engine through the Engine interface.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/engine.h"

namespace shearbox::protocol {

struct MechanicalEnergy {
  double translational = 0.0;  // J, 1/2 m v^2
  double rotational = 0.0;     // J, 1/2 w_b . I w_b
  double potential = 0.0;      // J, -m g . x (zero at the origin)
  std::optional<double> elastic;  // J, stored in the normal springs; unknown where the engine cannot say
  double kinetic() const { return translational + rotational; }
  // The known parts: without the elastic energy where it is unknown.
  double total() const { return translational + rotational + potential + elastic.value_or(0.0); }
};

MechanicalEnergy mechanical_energy(const Engine& engine, const WorldDefinition& world);

// Distribution of contact overlaps (overlap / smaller radius) sampled over a run: the largest
// seen, and percentiles from a histogram of fixed bins (1e-4 wide up to 2), so memory does not
// grow with the run.
class OverlapStatistics {
 public:
  void sample(const Engine& engine);
  double max_ratio() const { return max_ratio_; }
  double percentile(double fraction) const;  // upper edge of the bin holding that fraction
  std::int64_t samples() const { return samples_; }

  // The histogram as its non-empty bins {bin, count} (for checkpoints), and back; from_bins
  // throws std::invalid_argument for a bin outside [0, kBins] or a negative count.
  std::vector<std::array<std::int64_t, 2>> nonempty_bins() const;
  static OverlapStatistics from_bins(const std::vector<std::array<std::int64_t, 2>>& bins, std::int64_t samples,
                                     double max_ratio);

 private:
  static constexpr double kBinWidth = 1e-4;
  static constexpr std::size_t kBins = 20000;
  std::vector<std::int64_t> counts_ = std::vector<std::int64_t>(kBins + 1, 0);
  std::vector<double> scratch_;
  std::int64_t samples_ = 0;
  double max_ratio_ = 0.0;
};

}  // namespace shearbox::protocol
