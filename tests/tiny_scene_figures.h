// Measured figures of scenes/tiny.json that tests bound their results with.
#pragma once

namespace shearbox::testing {

// The bulk friction over the averaging window: the mean over packings and their standard
// deviation (results/tradeoff/tiny/report.md: reference dem-f0.02, seeds 1-3, 0.287 and 0.20).
inline constexpr double kTinyMuBMean = 0.287;
inline constexpr double kTinyMuBSpread = 0.20;

}  // namespace shearbox::testing
