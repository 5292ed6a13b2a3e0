// Contact constants of a pair of materials, computed once when the engine is built.
#pragma once

#include <vector>

#include "core/engine.h"
#include "scene/scene_spec.h"

namespace shearbox::dem {

struct ContactParameters {
  bool defined = false;           // the scene gives an interaction for this pair
  double effective_modulus = 0;   // E*, Pa: 1/E* = (1 - nu_a^2)/E_a + (1 - nu_b^2)/E_b
  double effective_shear_modulus = 0;  // G*, Pa: 1/G* = (2 - nu_a)/G_a + (2 - nu_b)/G_b
  double friction = 0;            // Coulomb coefficient
  double damping = 0;             // eta of restitution_damping.h, from the restitution
  double tangential_ratio = 0;    // k_t / k_n = 4 G* / E* (Mindlin)
  double sqrt_tangential_ratio = 0;
};

// Square table over materials, row-major: parameters(a, b) == parameters(b, a). A rigid side
// adds nothing to 1/E* and 1/G* (it does not deform).
class ContactTable {
 public:
  ContactTable() = default;
  ContactTable(const std::vector<protocol::MaterialDefinition>& materials,
               const std::vector<protocol::InteractionDefinition>& interactions, scene::ContactLaw law);

  const ContactParameters& operator()(int material_a, int material_b) const {
    return table_[static_cast<std::size_t>(material_a * material_count_ + material_b)];
  }
  int material_count() const { return material_count_; }
  bool any_friction() const;

 private:
  int material_count_ = 0;
  std::vector<ContactParameters> table_;
};

}  // namespace shearbox::dem
