// The normal control of the shear stage (protocol.normal_control): how the plate moves and what
// the normal force F_N is. Growth and loading are the same in every mode (the load P is reached
// under a floating plate); the mode takes over when shear starts, with the plate at z0.
//   constant_load       the plate floats under P:            F_N = P + W_P + W_M        (Eq. 14)
//   constant_stiffness  it floats under P + k (z - z0):     F_N = P + k (z - z0) + W_P + W_M
//   constant_volume     it is held at z0 (its velocity 0):  F_N = F_z(particles on plate) + W_M
// W_M is the weight of the particles above the shear plane. With k = 0 constant stiffness is
// constant load bit for bit; as k grows the plate's travel ~ dF / k vanishes and the mode tends
// to constant volume. The law is the protocol's, so every engine that moves a wall at a given
// velocity runs every mode.
#pragma once

#include "core/engine.h"
#include "protocol/top_plate.h"
#include "scene/scene_spec.h"

namespace shearbox::protocol {

class ShearNormalControl {
 public:
  explicit ShearNormalControl(const scene::Protocol& protocol)
      : mode_(protocol.normal_control), stiffness_(protocol.normal_stiffness) {}

  // Whether the plate follows its law in shear (else it is held).
  bool plate_free() const { return mode_ != scene::NormalControl::constant_volume; }

  // At the start of shear (and when a run resumes in it), with the plate at z0 (m).
  void begin_shear(TopPlate& plate, Engine& engine, double plate_z0) const {
    if (mode_ == scene::NormalControl::constant_volume) plate.hold(engine);
    if (mode_ == scene::NormalControl::constant_stiffness) plate.set_spring(stiffness_, plate_z0);
  }

  // What presses on the sample from above in shear, N: the plate's load and weight, or in
  // constant volume the particles' measured force on the held plate.
  double plate_load(const TopPlate& plate, const Engine& engine, double load) const {
    if (mode_ == scene::NormalControl::constant_volume) return plate.particle_force(engine);
    return plate.applied_load(engine, load) + plate.weight();
  }

 private:
  scene::NormalControl mode_;
  double stiffness_;  // N/m, k
};

}  // namespace shearbox::protocol
