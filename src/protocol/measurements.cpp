#include "protocol/measurements.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace shearbox::protocol {

MechanicalEnergy mechanical_energy(const Engine& engine, const WorldDefinition& world) {
  MechanicalEnergy energy;
  const BodyStateView view = engine.bodies();
  for (std::size_t b = 0; b < world.bodies.size(); ++b) {
    const double mass = world.bodies[b].mass;
    energy.translational += 0.5 * mass * view.velocity[b].squaredNorm();
    const Eigen::Vector3d body_angular_velocity = view.orientation[b].conjugate() * view.angular_velocity[b];
    energy.rotational +=
        0.5 * body_angular_velocity.cwiseProduct(body_angular_velocity).dot(world.bodies[b].principal_moments);
    energy.potential -= mass * world.gravity.dot(view.position[b]);
  }
  if (engine.capabilities().elastic_energy) energy.elastic = engine.elastic_energy();
  return energy;
}

void OverlapStatistics::sample(const Engine& engine) {
  scratch_.clear();
  engine.collect_overlap_ratios(scratch_);
  for (const double ratio : scratch_) {
    const auto bin = std::min(kBins, static_cast<std::size_t>(ratio / kBinWidth));
    ++counts_[bin];
    max_ratio_ = std::max(max_ratio_, ratio);
  }
  samples_ += static_cast<std::int64_t>(scratch_.size());
}

double OverlapStatistics::percentile(double fraction) const {
  if (samples_ == 0) return 0.0;
  const double wanted = fraction * static_cast<double>(samples_);
  std::int64_t seen = 0;
  for (std::size_t bin = 0; bin <= kBins; ++bin) {
    seen += counts_[bin];
    if (static_cast<double>(seen) >= wanted) return std::min(max_ratio_, static_cast<double>(bin + 1) * kBinWidth);
  }
  return max_ratio_;
}

std::vector<std::array<std::int64_t, 2>> OverlapStatistics::nonempty_bins() const {
  std::vector<std::array<std::int64_t, 2>> bins;
  for (std::size_t bin = 0; bin <= kBins; ++bin)
    if (counts_[bin] != 0) bins.push_back({static_cast<std::int64_t>(bin), counts_[bin]});
  return bins;
}

OverlapStatistics OverlapStatistics::from_bins(const std::vector<std::array<std::int64_t, 2>>& bins,
                                               std::int64_t samples, double max_ratio) {
  OverlapStatistics statistics;
  for (const auto& [bin, count] : bins) {
    if (bin < 0 || bin > static_cast<std::int64_t>(kBins) || count < 0)
      throw std::invalid_argument("overlap histogram: bin " + std::to_string(bin) + " count " + std::to_string(count) +
                                  " is out of range");
    statistics.counts_[static_cast<std::size_t>(bin)] = count;
  }
  statistics.samples_ = samples;
  statistics.max_ratio_ = max_ratio;
  return statistics;
}

}  // namespace shearbox::protocol
