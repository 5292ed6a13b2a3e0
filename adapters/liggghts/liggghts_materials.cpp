#include "liggghts/liggghts_materials.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/restitution_damping.h"

namespace shearbox::liggghts {
namespace {

// A rigid material becomes a very stiff LIGGGHTS one (LIGGGHTS has no rigid walls): this many
// times the stiffest elastic material, which changes E* of a contact by about 1/factor.
constexpr double kRigidStiffnessFactor = 1.0e4;
constexpr double kRigidPoissonRatio = 0.3;

// The coefficient LIGGGHTS must be given so that its closed-form damping equals the calibrated
// one of the DEM (restitution_damping.h). LIGGGHTS's Hertz damping is gamma = -2 sqrt(5/6) beta
// sqrt(S_n m*), beta = ln e / sqrt(ln^2 e + pi^2), the DEM's eta sqrt(S_n m*); with the force
// clipped at zero (limitForce on) the DEM's eta gives the requested e, so
//   beta = -eta / (2 sqrt(5/6)),  ln e_L = beta pi / sqrt(1 - beta^2).
double liggghts_restitution(double restitution) {
  const double eta = core::damping_for_restitution(scene::ContactLaw::hertz_mindlin, restitution);
  const double beta = -eta / (2.0 * std::sqrt(5.0 / 6.0));
  if (beta <= -1.0) throw std::invalid_argument("restitution: too small for LIGGGHTS's damping law");
  return std::exp(beta * std::numbers::pi / std::sqrt(1.0 - beta * beta));
}

// A per-type-pair matrix of an interaction property, row by row, for fix property/global.
template <class Value>
std::string pair_matrix(const protocol::WorldDefinition& world, Value value) {
  const std::size_t n = world.materials.size();
  std::string text;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) {
      double entry = 0.0;  // pairs that never touch (two rigid materials) get a neutral 0 / 1
      bool found = false;
      for (const auto& interaction : world.interactions)
        if ((interaction.material_a == static_cast<int>(a) && interaction.material_b == static_cast<int>(b)) ||
            (interaction.material_a == static_cast<int>(b) && interaction.material_b == static_cast<int>(a))) {
          entry = value(interaction);
          found = true;
        }
      if (!found) entry = value(protocol::InteractionDefinition{});
      text += fmt::format(" {:.17g}", entry);
    }
  return text;
}

}  // namespace

std::string liggghts_contact_model(const protocol::WorldDefinition& world) {
  double stiffest = 0.0;
  for (const auto& material : world.materials)
    if (!material.rigid) stiffest = std::max(stiffest, material.youngs_modulus);
  std::string youngs, poisson;
  for (const auto& material : world.materials) {
    youngs += fmt::format(" {:.17g}", material.rigid ? kRigidStiffnessFactor * stiffest : material.youngs_modulus);
    poisson += fmt::format(" {:.17g}", material.rigid ? kRigidPoissonRatio : material.poisson_ratio);
  }
  const std::size_t types = world.materials.size();
  std::string s = "# materials (atom type = scene material); a rigid one is " +
                  fmt::format("{:g}", kRigidStiffnessFactor) + " times the stiffest\n";
  s += "hard_particles yes\nfix m1 all property/global youngsModulus peratomtype" + youngs + "\n";
  s += "fix m2 all property/global poissonsRatio peratomtype" + poisson + "\n";
  s += fmt::format("fix m3 all property/global coefficientRestitution peratomtypepair {}{}\n", types,
                   pair_matrix(world, [](const protocol::InteractionDefinition& i) {
                     return i.restitution > 0.0 ? liggghts_restitution(i.restitution) : 1.0;
                   }));
  s += fmt::format("fix m4 all property/global coefficientFriction peratomtypepair {}{}\n", types,
                   pair_matrix(world, [](const protocol::InteractionDefinition& i) { return i.friction; }));
  s += fmt::format("pair_style gran {} limitForce on\npair_coeff * *\n", kWallModel);
  return s;
}

}  // namespace shearbox::liggghts
