#include "protocol/lab_figures.h"

#include <cmath>
#include <numbers>

namespace shearbox::protocol {
namespace {

double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

// The least-squares slope dz/dx of the records i in [first, last).
double least_squares_slope(std::span<const ShearPathPoint> path, std::size_t first, std::size_t last) {
  const double n = static_cast<double>(last - first);
  double mean_x = 0.0;
  double mean_z = 0.0;
  for (std::size_t i = first; i < last; ++i) {
    mean_x += path[i].shear_displacement;
    mean_z += path[i].dilation;
  }
  mean_x /= n;
  mean_z /= n;
  double sxz = 0.0;
  double sxx = 0.0;
  for (std::size_t i = first; i < last; ++i) {
    const double dx = path[i].shear_displacement - mean_x;
    sxz += dx * (path[i].dilation - mean_z);
    sxx += dx * dx;
  }
  return sxz / sxx;
}

}  // namespace

MaxDilationAngle max_dilation_angle(std::span<const ShearPathPoint> path, double half_width) {
  MaxDilationAngle best;
  if (path.size() < 2) return best;
  const double x_first = path.front().shear_displacement;
  const double x_last = path.back().shear_displacement;
  bool found = false;
  std::size_t first = 0;  // of the window of record i, moved forward with i
  std::size_t last = 0;   // one past it
  for (std::size_t i = 0; i < path.size(); ++i) {
    const double x = path[i].shear_displacement;
    if (x - half_width < x_first || x + half_width > x_last) continue;
    while (path[first].shear_displacement < x - half_width) ++first;
    while (last < path.size() && path[last].shear_displacement <= x + half_width) ++last;
    if (last - first < 2) continue;
    const double psi = degrees(std::atan(least_squares_slope(path, first, last)));
    if (!found || psi > best.psi_deg) best = {psi, x};
    found = true;
  }
  return best;
}

LabFigures lab_figures(std::span<const ShearPathPoint> path, double shear_displacement, double residual_fraction) {
  LabFigures figures;
  if (path.empty()) return figures;
  const ShearPathPoint* peak = &path.front();
  for (const ShearPathPoint& p : path)
    if (p.tau > peak->tau) peak = &p;
  figures.tau_peak = peak->tau;
  figures.sigma_peak = peak->sigma;
  figures.phi_peak_deg = degrees(std::atan2(peak->tau, peak->sigma));
  figures.shear_displacement_at_peak = peak->shear_displacement;

  const double residual_from = (1.0 - residual_fraction) * shear_displacement;
  double tau_sum = 0.0;
  double sigma_sum = 0.0;
  int count = 0;
  for (const ShearPathPoint& p : path) {
    if (p.shear_displacement < residual_from) continue;
    tau_sum += p.tau;
    sigma_sum += p.sigma;
    ++count;
  }
  if (count > 0) {
    figures.tau_residual = tau_sum / count;
    figures.sigma_residual = sigma_sum / count;
    figures.phi_residual_deg = degrees(std::atan2(figures.tau_residual, figures.sigma_residual));
  }
  const MaxDilationAngle psi = max_dilation_angle(path, kDilationSmoothingFraction * shear_displacement);
  figures.psi_max_deg = psi.psi_deg;
  figures.shear_displacement_at_psi_max = psi.shear_displacement;
  return figures;
}

}  // namespace shearbox::protocol
