#include "protocol/fabric.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

namespace shearbox::protocol {
namespace {

struct PairNormal {
  int body_a;  // < body_b
  int body_b;
  Eigen::Vector3d normal;  // unit, from body_a's sphere to body_b's
};

// One summed normal per pair of bodies, in the order of the pairs' indices (deterministic).
std::vector<PairNormal> pair_normals(std::span<const ContactView> contacts) {
  std::vector<PairNormal> pairs;
  for (const ContactView& c : contacts) {
    if (c.body_b == kWallBody || c.body_a == c.body_b) continue;
    const Eigen::Vector3d a_to_b = (c.to - c.from).normalized();
    if (c.body_a < c.body_b) pairs.push_back({c.body_a, c.body_b, a_to_b});
    else pairs.push_back({c.body_b, c.body_a, -a_to_b});
  }
  std::stable_sort(pairs.begin(), pairs.end(), [](const PairNormal& x, const PairNormal& y) {
    return std::pair{x.body_a, x.body_b} < std::pair{y.body_a, y.body_b};
  });
  std::vector<PairNormal> merged;
  for (const PairNormal& p : pairs) {
    if (!merged.empty() && merged.back().body_a == p.body_a && merged.back().body_b == p.body_b)
      merged.back().normal += p.normal;
    else
      merged.push_back(p);
  }
  for (PairNormal& p : merged) p.normal.normalize();
  return merged;
}

// The eigenvector's sign fixed: the first nonzero of z, x, y positive.
Eigen::Vector3d canonical_sign(Eigen::Vector3d v) {
  for (const int axis : {2, 0, 1}) {
    if (std::abs(v[axis]) > 1e-12) return v[axis] < 0.0 ? Eigen::Vector3d(-v) : v;
  }
  return v;
}

}  // namespace

FabricFigures measure_fabric(std::span<const ContactView> contacts, std::size_t body_count) {
  FabricFigures figures;
  const std::vector<PairNormal> pairs = pair_normals(contacts);
  if (pairs.empty()) return figures;
  Eigen::Matrix3d fabric = Eigen::Matrix3d::Zero();
  for (const PairNormal& p : pairs) fabric += p.normal * p.normal.transpose();
  const double count = static_cast<double>(pairs.size());
  fabric /= count;
  figures.contacts = static_cast<std::int64_t>(pairs.size());
  figures.coordination = 2.0 * count / static_cast<double>(body_count);
  figures.tensor = {fabric(0, 0), fabric(1, 1), fabric(2, 2), fabric(0, 1), fabric(0, 2), fabric(1, 2)};
  const Eigen::Matrix3d deviator = fabric - Eigen::Matrix3d::Identity() / 3.0;
  figures.anisotropy = std::sqrt(1.5 * (deviator.array() * deviator.array()).sum());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(fabric);  // eigenvalues ascending
  figures.principal_value = eigen.eigenvalues()(2);
  const Eigen::Vector3d direction = canonical_sign(eigen.eigenvectors().col(2));
  figures.principal_direction = {direction.x(), direction.y(), direction.z()};
  return figures;
}

FabricFigures measure_fabric(const Engine& engine) {
  std::vector<ContactView> contacts;
  engine.collect_contacts(contacts);
  return measure_fabric(contacts, engine.bodies().position.size());
}

}  // namespace shearbox::protocol
