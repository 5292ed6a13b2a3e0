#include "dem/team_shares.h"

#include <algorithm>
#include <cmath>

namespace shearbox::dem {

void TeamShares::reset(int team) {
  boundary_.resize(static_cast<std::size_t>(team) + 1);
  for (int t = 0; t <= team; ++t) boundary_[static_cast<std::size_t>(t)] = static_cast<double>(t) / team;
  moved_boundary_ = boundary_;
  seconds_.assign(static_cast<std::size_t>(team), ThreadSeconds{});
  steps_measured_ = 0;
}

TeamShares::Range TeamShares::range(int thread, std::int64_t count) const {
  // Every thread rounds the same boundaries the same way, so the ranges neither overlap nor leave
  // a gap; the last ends at count exactly.
  auto at = [&](int t) {
    return t == team() ? count : std::llround(boundary_[static_cast<std::size_t>(t)] * static_cast<double>(count));
  };
  return {at(thread), at(thread + 1)};
}

void TeamShares::end_step() {
  if (team() == 1 || ++steps_measured_ < kStepsPerBalance) return;
  const auto team_size = static_cast<std::size_t>(team());
  auto share_now = [&](std::size_t t) { return boundary_[t + 1] - boundary_[t]; };
  double total_rate = 0.0;  // shares finished per second
  bool measured = true;     // every thread's clock moved (a loop too short for it: nothing to balance)
  for (std::size_t t = 0; t < team_size; ++t) {
    measured = measured && seconds_[t].seconds > 0.0;
    if (measured) total_rate += share_now(t) / seconds_[t].seconds;
  }
  if (measured) {
    // Half way to the shares that balance (the times are noisy: half way converges on steady work
    // and damps a stray measurement); they still sum to one. Those below the floor are raised to
    // it and the others scaled to make room, so that a thread the kernel set aside for a while
    // keeps work to measure its rate on.
    auto halfway = [&](std::size_t t) {
      return share_now(t) + 0.5 * (share_now(t) / seconds_[t].seconds / total_rate - share_now(t));
    };
    const double smallest_share = 0.25 / static_cast<double>(team_size);
    double floored = 0.0;  // the shares raised to the floor
    double rest = 0.0;     // the others
    for (std::size_t t = 0; t < team_size; ++t) {
      if (halfway(t) < smallest_share) floored += smallest_share;
      else rest += halfway(t);
    }
    // Every new share is computed from the old boundaries, so the new ones are written after.
    for (std::size_t t = 0; t + 1 < team_size; ++t)
      moved_boundary_[t + 1] =
          moved_boundary_[t] + (halfway(t) < smallest_share ? smallest_share : halfway(t) * (1.0 - floored) / rest);
    std::copy(moved_boundary_.begin(), moved_boundary_.end() - 1, boundary_.begin());
  }
  seconds_.assign(team_size, ThreadSeconds{});
  steps_measured_ = 0;
}

}  // namespace shearbox::dem
