// The shear stage of a run's series.csv (rows with stage "shear"), one entry per record. One type
// for every reader: run folders, sweeps and compare (two types of this name once broke the ODR).
#pragma once

#include <vector>

namespace shearbox::report {

struct ShearCurve {
  std::vector<double> x_star;  // shear displacement / D
  std::vector<double> z_star;  // plate rise / D
  std::vector<double> mu_b;    // F_S / F_N
};

}  // namespace shearbox::report
