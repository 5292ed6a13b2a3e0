// DIR/report.md of a sweep: the aggregate per point (mean and standard deviation over packings),
// the Mohr-Coulomb envelope when the study asks for it, the failed members, and the figures:
// mu_b(x*) and z*(x*) per point (mean over its packings) and the summary plots against the
// study's summary axis.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "report/shear_curve.h"
#include "study/study_spec.h"
#include "study/sweep_results.h"

namespace shearbox::study {

// The mean over curves, each interpolated linearly on `samples` points of x* from 0 to the
// smallest final x* among them; empty when no curve reaches past 0.
struct MeanCurve {
  std::vector<double> x_star, mu_b, z_star;
};
MeanCurve mean_shear_curve(const std::vector<report::ShearCurve>& curves, std::size_t samples);

// Writes report.md and its PNG figures into `directory` (the sweep's DIR). `command` is the
// command line that regenerates the sweep. A missing gnuplot leaves the figures out and says so
// in the report; it is not an error.
void write_sweep_report(const std::filesystem::path& directory, const std::string& command, const StudySpec& study,
                        const std::vector<StudyMember>& members, const std::vector<MemberOutcome>& outcomes);

}  // namespace shearbox::study
