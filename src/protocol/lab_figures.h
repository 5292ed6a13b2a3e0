// The figures a geotechnical lab reports of a direct shear test, from the shear stage's records.
//
// tau = F_S / A and sigma = F_N / A with A the box's nominal plan area L x W (not reduced as the
// halves slide apart), per record (forces averaged over the output interval).
//   peak        the record of largest tau: tau_peak, sigma_peak (its sigma), the shear
//               displacement there, phi_peak = atan(tau_peak / sigma_peak)
//   residual    tau and sigma averaged over the records of the last residual_fraction of the
//               shear displacement S; phi_residual = atan(tau_residual / sigma_residual)
//   psi_max     the largest dilation angle atan(dz/dx), z the plate's rise: at each record whose
//               window x +- h lies within the curve, dz/dx is the least-squares slope of the
//               records in the window (h = kDilationSmoothingFraction S, so the smoothing does
//               not depend on the scale or the record interval's size against S)
#pragma once

#include <span>

namespace shearbox::protocol {

struct ShearPathPoint {
  double shear_displacement = 0.0;  // m, x
  double dilation = 0.0;            // m, plate height - its height when shear started
  double sigma = 0.0;               // Pa, F_N / A
  double tau = 0.0;                 // Pa, F_S / A
};

struct LabFigures {
  double tau_peak = 0.0;                    // Pa
  double sigma_peak = 0.0;                  // Pa, at the peak record
  double phi_peak_deg = 0.0;                // degrees
  double shear_displacement_at_peak = 0.0;  // m
  double tau_residual = 0.0;                // Pa
  double sigma_residual = 0.0;              // Pa
  double phi_residual_deg = 0.0;            // degrees
  double psi_max_deg = 0.0;                 // degrees (0 if no record has a whole window)
  double shear_displacement_at_psi_max = 0.0;  // m
};

// Half width of psi_max's smoothing window, as a fraction of the shear displacement S.
inline constexpr double kDilationSmoothingFraction = 0.05;

struct MaxDilationAngle {
  double psi_deg = 0.0;             // degrees
  double shear_displacement = 0.0;  // m, where it is reached
};

// psi_max of the path (records in increasing x), smoothing half width `half_width` (m).
MaxDilationAngle max_dilation_angle(std::span<const ShearPathPoint> path, double half_width);

// All the figures; `shear_displacement` is S (m), `residual_fraction` in (0, 1].
LabFigures lab_figures(std::span<const ShearPathPoint> path, double shear_displacement, double residual_fraction);

}  // namespace shearbox::protocol
