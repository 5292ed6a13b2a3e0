// Elementary cases with closed forms, for any backend: each is a small WorldDefinition run
// through the Engine interface, and reports what it measured against the closed form.
//
//   drop       a sphere hits a rigid plane at v (no gravity): rebound / approach speed = e
//   oblique    a sphere hits the plane at (v_t, -v_n): in gross sliding (v_t > 7/2 mu (1+e) v_n)
//              v_t drops by mu (1+e) v_n and w = 5/2 mu (1+e) v_n / r; else it leaves rolling,
//              v_t' = 5/7 v_t, w = v_t' / r (rigid-body theory, no tangential compliance)
//   incline    a flat 4-sphere clump on a plane tilted by theta (gravity tilted instead): it
//              sticks for tan theta < mu and slides with a = g (sin theta - mu cos theta) above
//              (for tan theta <= 1: beyond, this clump tips over and the case says so)
//   column     spheres settled in a square column with frictionless side walls: the floor
//              carries the whole weight, p = W / A
//
// The cases are scale-free: `alpha` applies the similarity rules (length ~ alpha, time and speed
// ~ alpha^(1/2), E ~ alpha), so the expected dimensionless answers do not change with it.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/engine.h"

namespace shearbox::protocol {

// Makes the engine under test from a world (the backend and its numerics are the caller's).
using EngineFactory = std::function<std::unique_ptr<Engine>(const WorldDefinition&)>;

struct ElementaryParameters {
  double youngs_modulus = 58.0e6;  // Pa, of the grains (Table 1); walls are rigid
  double poisson_ratio = 0.3;
  double density = 2545.0;         // kg/m^3 (Table 1)
  double diameter = 7.31e-3;       // m, of the spheres (Table 1's mean D)
  double alpha = 1.0;              // similarity scale applied to all of the above and the speeds
  std::vector<double> drop_restitutions{0.3, 0.5, 0.7, 0.9};
  double impact_friction = 0.1;     // oblique impact
  double impact_restitution = 0.5;  // oblique impact
  double incline_friction = 0.5;    // clump-plane
  double column_friction = 0.5;     // sphere-sphere and sphere-floor; side walls frictionless
  double column_restitution = 0.3;
};

struct ElementaryResult {
  std::string name;       // e.g. "drop e=0.5"
  std::string quantity;   // what was measured, with its unit
  double expected = 0.0;  // closed form
  double measured = 0.0;
  double reference = 0.0;  // the error's denominator: |expected|, or the scale stated in `note`
  double error = 0.0;      // |measured - expected| / reference
  bool finished = true;    // false: the engine failed (NumericalFailure), `note` says how
  std::string note;
  std::int64_t steps = 0;
  double time_step = 0.0;          // s
  double wall_time_s = 0.0;
  double max_overlap_ratio = 0.0;  // largest overlap / smaller radius over the case
};

// One case as data: its world at the start, how long it runs, and the rows it reports with their
// closed forms. The in-process runner (run_elementary_cases) and LIGGGHTS's decks
// (adapters/liggghts/liggghts_elementary.h) run these same set-ups and score what they observed
// through set_measured, so the closed forms and the measures are written once.
enum class ElementaryKind {
  drop,           // body 0 bounces on wall 0 (no gravity) until it has left it, at most `duration`
  oblique,        // the same with a tangential speed; two rows: loss of tangential speed, spin about y
  incline_stick,  // settle for `settle`, then body 0's drift along x over `duration`
  incline_slide,  // settle for `settle`, then body 0's mean acceleration along x over `duration`
  column,         // stepped in chunks of `chunk` until the kinetic energy is below `quiet_energy`
                  // (at most `duration`); the pressure on wall 0 (the floor)
};

struct ElementaryCase {
  ElementaryKind kind = ElementaryKind::drop;
  WorldDefinition world;
  std::vector<ElementaryResult> rows;  // name, quantity, expected, reference, note; measured by set_measured
  double settle = 0.0;                 // s, incline: before the window
  double duration = 0.0;               // s: the time limit (drop, oblique, column) or the window (incline)
  double chunk = 0.0;                  // s, column: how often the kinetic energy is checked
  double quiet_energy = 0.0;           // J, column: settled below this kinetic energy
  double floor_area = 0.0;             // m^2, column: the floor pressure is -F_z / floor_area
};

// The cases in the order above, with their closed forms.
std::vector<ElementaryCase> elementary_cases(const ElementaryParameters& parameters);

// What an engine saw in a case (the fields its kind uses).
struct ElementaryObservation {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          // m/s, body 0 at the end (drop, oblique)
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // rad/s, body 0 at the end, world frame (oblique)
  double drift = 0.0;                                          // m, body 0 along x over the window (incline)
  double acceleration = 0.0;                                   // m/s^2, body 0 along x over the window (incline)
  double floor_force_z = 0.0;                                  // N, wall 0's force along z at the end (column)
  double kinetic_energy = 0.0;                                 // J, at the end (column)
  bool completed = true;  // drop, oblique: left the floor within `duration`; column: settled
};

// Fills the rows' measured values, errors and notes from the observation; a non-finite measured
// value leaves its row unfinished. Rows already unfinished (the engine failed) are left as they are.
void set_measured(ElementaryCase& elementary_case, const ElementaryObservation& observation);

// Every case for one engine, in the order above. Never throws for an engine failure: the case
// is reported unfinished.
std::vector<ElementaryResult> run_elementary_cases(const EngineFactory& make_engine,
                                                   const ElementaryParameters& parameters);

}  // namespace shearbox::protocol
