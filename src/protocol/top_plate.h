// The floating top plate: one vertical degree of freedom, mass m_p, the load P and its weight
// pressing down, the particles pushing up. The law lives here once for every backend; the
// engine only moves the plate (a wall) at the velocity this sets.
//   m_p dv/dt = F_z(particles on plate) + m_p g_z - P - k (z - z0)        (g_z < 0)
// integrated by semi-implicit Euler with the particle force of the step just taken. k is the
// stiffness of constant normal stiffness (a spring between the plate and a fixed frame, at rest
// at z0; 0 for a constant load): the plate rising by dz raises the load by k dz. The spring is
// taken at the end of the step, z' = z + dt v', so any k is stable:
//   v' = [v + dt/m_p (F_z + m_p g_z - P - k (z - z0))] / (1 + k dt^2 / m_p)
// With k = 0 this is the constant-load law, bit for bit. Constant volume holds the plate (hold).
// An engine that can (EngineCapabilities::floating_walls: Bullet's rigid contacts) solves the law
// in its own solver.
#pragma once

#include "core/engine.h"

namespace shearbox::protocol {

class TopPlate {
 public:
  TopPlate(int wall, double mass, double gravity_z) : wall_(wall), mass_(mass), gravity_z_(gravity_z) {}

  // After a step: updates the velocity from the plate's force balance and hands it to the engine.
  // An engine that floats the plate itself (Engine::float_wall) is handed the downward force
  // instead, P + k (z - z0) at the height now (the spring explicit there).
  void advance(Engine& engine, double load, double time_step) {
    if (engine.capabilities().floating_walls) {
      engine.float_wall(wall_, mass_, applied_load(engine, load));
      velocity_ = engine.wall_velocity_z(wall_);
      return;
    }
    velocity_ = (velocity_ + time_step * (particle_force(engine) + mass_ * gravity_z_ - applied_load(engine, load)) / mass_) /
                (1.0 + stiffness_ * time_step * time_step / mass_);
    engine.set_wall_velocity(wall_, Eigen::Vector3d(0.0, 0.0, velocity_));
  }
  // The load on the plate now, N: P + k (z - z0).
  double applied_load(const Engine& engine, double load) const {
    return load + stiffness_ * (height(engine) - rest_height_);
  }
  // From now on the plate is also held by a spring of stiffness k (N/m) at rest at z0 (m).
  void set_spring(double stiffness, double rest_height) {
    stiffness_ = stiffness;
    rest_height_ = rest_height;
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
  double particle_force(const Engine& engine) const { return engine.wall_force(wall_).z(); }  // N, upward
  double height(const Engine& engine) const { return engine.wall_point(wall_).z(); }  // m
  double weight() const { return -mass_ * gravity_z_; }  // N, W_P

 private:
  int wall_;
  double mass_;       // kg
  double gravity_z_;  // m/s^2
  double velocity_ = 0.0;
  double stiffness_ = 0.0;    // N/m, k
  double rest_height_ = 0.0;  // m, z0
};

}  // namespace shearbox::protocol
