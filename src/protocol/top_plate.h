// The floating top plate: one vertical degree of freedom, mass m_p, the load P and its weight
// pressing down, the particles pushing up. The law lives here once for every backend; the
// engine only moves the plate (a wall) at the velocity this sets.
//   m_p dv/dt = F_z(particles on plate) + m_p g_z - P        (g_z < 0)
// integrated by semi-implicit Euler with the particle force of the step just taken.
#pragma once

#include "core/engine.h"

namespace shearbox::protocol {

class TopPlate {
 public:
  TopPlate(int wall, double mass, double gravity_z) : wall_(wall), mass_(mass), gravity_z_(gravity_z) {}

  // After a step: updates the velocity from the plate's force balance and hands it to the engine.
  void advance(Engine& engine, double load, double time_step) {
    const double particle_force = engine.wall_force(wall_).z();
    velocity_ += time_step * (particle_force + mass_ * gravity_z_ - load) / mass_;
    engine.set_wall_velocity(wall_, Eigen::Vector3d(0.0, 0.0, velocity_));
  }
  void hold(Engine& engine) {
    velocity_ = 0.0;
    engine.set_wall_velocity(wall_, Eigen::Vector3d::Zero());
  }
  void set_velocity(Engine& engine, double velocity) {
    velocity_ = velocity;
    engine.set_wall_velocity(wall_, Eigen::Vector3d(0.0, 0.0, velocity_));
  }

  double velocity() const { return velocity_; }  // m/s
  double height(const Engine& engine) const { return engine.wall_point(wall_).z(); }  // m
  double weight() const { return -mass_ * gravity_z_; }  // N, W_P

 private:
  int wall_;
  double mass_;       // kg
  double gravity_z_;  // m/s^2
  double velocity_ = 0.0;
};

}  // namespace shearbox::protocol
