// The contact physics every engine shares: the effective properties of a pair of materials, the
// normal stiffness of the contact laws (written here once: the DEM's force, its critical step and
// Bullet's soft contact use it), and the table of contact constants computed once per world.
#pragma once

#include <cmath>
#include <vector>

#include "core/engine.h"
#include "scene/scene_spec.h"

namespace shearbox::core {

// What one side adds to the pair's compliances, 1/Pa: (1 - nu^2)/E to 1/E*, and (2 - nu)/G with
// G = E / (2 (1 + nu)) to 1/G*. A rigid material does not deform: it adds nothing.
inline double normal_compliance(const protocol::MaterialDefinition& m) {
  return m.rigid ? 0.0 : (1.0 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus;
}
inline double shear_compliance(const protocol::MaterialDefinition& m) {
  return m.rigid ? 0.0 : 2.0 * (2.0 - m.poisson_ratio) * (1.0 + m.poisson_ratio) / m.youngs_modulus;
}

// Hertz's tangent stiffness S_n = dF_n/dd = 2 E* sqrt(R* d), N/m, at the overlap d (m).
inline double hertz_normal_stiffness(double effective_modulus, double effective_radius, double overlap) {
  return 2.0 * effective_modulus * std::sqrt(effective_radius * overlap);
}

// The linear law's k_n: Hertz's tangent stiffness at the reference overlap
// d_ref = reference_overlap * smaller_radius, k_n = 2 E* sqrt(R* d_ref), N/m.
inline double linear_normal_stiffness(double effective_modulus, double effective_radius, double reference_overlap,
                                      double smaller_radius) {
  return 2.0 * effective_modulus * std::sqrt(effective_radius * reference_overlap * smaller_radius);
}


struct ContactParameters {
  bool defined = false;           // the scene gives an interaction for this pair
  double effective_modulus = 0;   // E*, Pa: 1/E* = (1 - nu_a^2)/E_a + (1 - nu_b^2)/E_b
  double effective_shear_modulus = 0;  // G*, Pa: 1/G* = (2 - nu_a)/G_a + (2 - nu_b)/G_b
  double friction = 0;            // Coulomb coefficient
  double damping = 0;             // eta of restitution_damping.h, from the restitution
  double tangential_ratio = 0;    // k_t / k_n = 4 G* / E* (Mindlin)
  double sqrt_tangential_ratio = 0;
};
// Hot: read for every contact in force each step. 1 (+ 7 padding) + 6 x 8 bytes.
static_assert(sizeof(ContactParameters) == 56, "ContactParameters is hot: keep it at 56 bytes or restate its size");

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

}  // namespace shearbox::core
