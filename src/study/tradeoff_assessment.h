// The assessment of `shearbox tradeoff` (report/tradeoff_report.h states the rule): each setting's
// error of mu_b_mean, mu_b_peak and dilation_final against the reference, the noise floor (the
// reference's spread over its seeds) and whether the setting is within tolerance.
#pragma once

#include <vector>

#include "report/tradeoff_report.h"

namespace shearbox::study {

// The assessment of every setting against settings[reference].
std::vector<report::SettingAssessment> assess_tradeoff(const std::vector<report::TradeoffSettingRuns>& settings,
                                                       std::size_t reference);

}  // namespace shearbox::study
