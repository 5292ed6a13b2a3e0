// A Bullet collision algorithm for bodies made of spheres (docs/bullet.md, "Cost").
//
// Bullet's btCompoundCollisionAlgorithm keeps one child algorithm, and so one persistent
// manifold, for every pair of children whose boxes overlap, and an infinite plane overlaps every
// child's box: on the settled 993-pair pour 2,400 contacts needed 16,641 manifolds. A clump here
// is a set of spheres, and each of its contacts is a sphere against a sphere, a plane or a box:
// exact closed forms. This algorithm tests every child pair of two bodies exactly and keeps a
// manifold (of one point) only for a pair that touches or is within the contact breaking
// threshold (0.02 of a grain's bounding radius), released as soon as it is not. The manifold
// persists while the pair is that close, so Bullet's warm starting sees the same point.
//
// Registered for compound-compound, compound-sphere, compound-plane and compound-box pairs
// (both orders); sphere-sphere and sphere-wall pairs keep Bullet's own exact algorithms.
#pragma once

#include <memory>

class btCollisionDispatcher;

namespace shearbox::bullet {

// Registers the algorithm on `dispatcher` for the pairs above; the returned object owns the
// create functions and must outlive the dispatcher's use of them.
class SphereSetAlgorithms {
 public:
  explicit SphereSetAlgorithms(btCollisionDispatcher& dispatcher);
  ~SphereSetAlgorithms();
  SphereSetAlgorithms(const SphereSetAlgorithms&) = delete;
  SphereSetAlgorithms& operator=(const SphereSetAlgorithms&) = delete;

 private:
  struct CreateFunctions;
  std::unique_ptr<CreateFunctions> functions_;
};

}  // namespace shearbox::bullet
