#include "core/contact_parameters.h"

#include <cmath>
#include <map>
#include <stdexcept>

#include "core/restitution_damping.h"

namespace shearbox::core {

ContactTable::ContactTable(const std::vector<protocol::MaterialDefinition>& materials,
                           const std::vector<protocol::InteractionDefinition>& interactions,
                           scene::ContactLaw law)
    : material_count_(static_cast<int>(materials.size())),
      table_(materials.size() * materials.size()) {
  std::map<double, double> damping_of_restitution;  // the bisection is costly: once per value
  for (const auto& interaction : interactions) {
    const auto& a = materials.at(static_cast<std::size_t>(interaction.material_a));
    const auto& b = materials.at(static_cast<std::size_t>(interaction.material_b));
    const double compliance = normal_compliance(a) + normal_compliance(b);
    if (compliance <= 0.0)
      throw std::invalid_argument("interaction " + a.name + "-" + b.name + ": both materials are rigid");
    auto [it, inserted] = damping_of_restitution.try_emplace(interaction.restitution, 0.0);
    if (inserted) it->second = damping_for_restitution(law, interaction.restitution);
    ContactParameters p;
    p.defined = true;
    p.effective_modulus = 1.0 / compliance;
    p.effective_shear_modulus = 1.0 / (shear_compliance(a) + shear_compliance(b));
    p.friction = interaction.friction;
    p.damping = it->second;
    p.tangential_ratio = 4.0 * p.effective_shear_modulus / p.effective_modulus;
    p.sqrt_tangential_ratio = std::sqrt(p.tangential_ratio);
    table_[static_cast<std::size_t>(interaction.material_a * material_count_ + interaction.material_b)] = p;
    table_[static_cast<std::size_t>(interaction.material_b * material_count_ + interaction.material_a)] = p;
  }
}

bool ContactTable::any_friction() const {
  for (const auto& p : table_)
    if (p.defined && p.friction > 0.0) return true;
  return false;
}

}  // namespace shearbox::core
