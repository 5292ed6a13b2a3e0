#include "bullet/sphere_set_algorithm.h"

#include <btBulletCollisionCommon.h>
#include <BulletCollision/CollisionDispatch/btActivatingCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>

#include <memory>
#include <vector>

namespace shearbox::bullet {
namespace {

bool is_sphere_set(const btCollisionShape* shape) {
  const int type = shape->getShapeType();
  return type == COMPOUND_SHAPE_PROXYTYPE || type == SPHERE_SHAPE_PROXYTYPE;
}

// A body's spheres: a compound's children (the engine builds compounds of spheres only) or the
// sphere itself, as child 0.
int sphere_count(const btCollisionObjectWrapper* body) {
  const btCollisionShape* shape = body->getCollisionShape();
  return shape->getShapeType() == COMPOUND_SHAPE_PROXYTYPE ? static_cast<const btCompoundShape*>(shape)->getNumChildShapes() : 1;
}

struct ChildSphere {
  const btSphereShape* shape = nullptr;
  btTransform transform;  // world
  btScalar radius() const { return shape->getRadius(); }
  const btVector3& centre() const { return transform.getOrigin(); }
};

ChildSphere child_sphere(const btCollisionObjectWrapper* body, int child) {
  const btCollisionShape* shape = body->getCollisionShape();
  if (shape->getShapeType() != COMPOUND_SHAPE_PROXYTYPE)
    return {static_cast<const btSphereShape*>(shape), body->getWorldTransform()};
  const auto* compound = static_cast<const btCompoundShape*>(shape);
  return {static_cast<const btSphereShape*>(compound->getChildShape(child)),
          body->getWorldTransform() * compound->getChildTransform(child)};
}

// Where a sphere A is closest to a part B: the unit normal from B towards A's centre, the point
// on B's surface, and the signed distance between the surfaces (negative: overlap). Returns
// false when the distance is at least `reach`.
struct Touch {
  btVector3 normal_on_b;
  btVector3 point_on_b;
  btScalar distance = 0;
};

bool sphere_on_sphere(const ChildSphere& a, const ChildSphere& b, btScalar reach, Touch& touch) {
  const btVector3 between = a.centre() - b.centre();
  const btScalar length = between.length();
  touch.distance = length - a.radius() - b.radius();
  if (touch.distance >= reach) return false;
  // Coincident centres have no normal: any direction is as good (Bullet's choice, +x).
  touch.normal_on_b = length > SIMD_EPSILON ? between / length : btVector3(1, 0, 0);
  touch.point_on_b = b.centre() + touch.normal_on_b * b.radius();
  return true;
}

// btStaticPlaneShape: n . x = c in the wall's frame; only the side the normal points to is outside.
bool sphere_on_plane(const ChildSphere& a, const btStaticPlaneShape& plane, const btTransform& pose, btScalar reach,
                     Touch& touch) {
  const btVector3 normal = pose.getBasis() * plane.getPlaneNormal();
  const btVector3 on_plane = pose * (plane.getPlaneNormal() * plane.getPlaneConstant());
  const btScalar height = normal.dot(a.centre() - on_plane);
  touch.distance = height - a.radius();
  if (touch.distance >= reach) return false;
  touch.normal_on_b = normal;
  touch.point_on_b = a.centre() - normal * height;
  return true;
}

// btBoxShape: the closest point of the box (half extents with margin) to the centre; a centre
// inside the box leaves by the face nearest to it (as btSphereBoxCollisionAlgorithm does).
bool sphere_on_box(const ChildSphere& a, const btBoxShape& box, const btTransform& pose, btScalar reach, Touch& touch) {
  const btVector3 half = box.getHalfExtentsWithMargin();
  const btVector3 centre = pose.invXform(a.centre());
  btVector3 closest = centre;
  closest.setMax(-half);
  closest.setMin(half);
  const btVector3 outside = centre - closest;
  const btScalar gap = outside.length();
  btVector3 normal_local;
  btVector3 point_local = closest;
  if (gap > SIMD_EPSILON) {
    touch.distance = gap - a.radius();
    normal_local = outside / gap;
  } else {
    int axis = 0;
    btScalar depth = half[0] - btFabs(centre[0]);
    for (int i = 1; i < 3; ++i) {
      const btScalar d = half[i] - btFabs(centre[i]);
      if (d < depth) {
        depth = d;
        axis = i;
      }
    }
    normal_local.setZero();
    normal_local[axis] = centre[axis] < 0 ? -1 : 1;
    point_local[axis] = normal_local[axis] * half[axis];
    touch.distance = -depth - a.radius();
  }
  if (touch.distance >= reach) return false;
  touch.normal_on_b = pose.getBasis() * normal_local;
  touch.point_on_b = pose * point_local;
  return true;
}

class SphereSetAlgorithm final : public btActivatingCollisionAlgorithm {
 public:
  SphereSetAlgorithm(const btCollisionAlgorithmConstructionInfo& info, const btCollisionObjectWrapper* body0,
                     const btCollisionObjectWrapper* body1)
      : btActivatingCollisionAlgorithm(info, body0, body1) {}
  ~SphereSetAlgorithm() override {
    for (const TouchingPair& pair : pairs_) m_dispatcher->releaseManifold(pair.manifold);
  }

  void processCollision(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                        const btDispatcherInfo&, btManifoldResult* result) override {
    for (TouchingPair& pair : pairs_) pair.touching = false;
    // A: a sphere set; B: a sphere set or a wall. The result's bodies stay the call's order.
    const bool a_is_body0 = is_sphere_set(body0->getCollisionShape());
    const btCollisionObjectWrapper* a = a_is_body0 ? body0 : body1;
    const btCollisionObjectWrapper* b = a_is_body0 ? body1 : body0;
    const bool b_spheres = is_sphere_set(b->getCollisionShape());
    const int a_count = sphere_count(a);
    const int b_count = b_spheres ? sphere_count(b) : 1;
    // Points are kept up to the manifold's breaking threshold, as Bullet's own algorithms keep
    // them: a resting contact that Baumgarte's correction lifts by a hair keeps its point and its
    // warm-start impulse (the solver takes only the points that touch).
    const btScalar reach = btMin(body0->getCollisionShape()->getContactBreakingThreshold(gContactBreakingThreshold),
                                 body1->getCollisionShape()->getContactBreakingThreshold(gContactBreakingThreshold));
    for (int i = 0; i < a_count; ++i) {
      const ChildSphere sphere_a = child_sphere(a, i);
      for (int j = 0; j < b_count; ++j) {
        Touch touch;
        ChildSphere sphere_b;
        if (b_spheres) {
          sphere_b = child_sphere(b, j);
          if (!sphere_on_sphere(sphere_a, sphere_b, reach, touch)) continue;
        } else if (b->getCollisionShape()->getShapeType() == STATIC_PLANE_PROXYTYPE) {
          if (!sphere_on_plane(sphere_a, *static_cast<const btStaticPlaneShape*>(b->getCollisionShape()),
                               b->getWorldTransform(), reach, touch))
            continue;
        } else if (!sphere_on_box(sphere_a, *static_cast<const btBoxShape*>(b->getCollisionShape()),
                                  b->getWorldTransform(), reach, touch)) {
          continue;
        }
        add_point(body0, body1, a_is_body0, a, i, sphere_a, b, b_spheres ? j : -1, sphere_b, touch, result);
      }
    }
    // A pair beyond reach gives its manifold back.
    for (std::size_t p = 0; p < pairs_.size();) {
      if (pairs_[p].touching) {
        ++p;
        continue;
      }
      m_dispatcher->releaseManifold(pairs_[p].manifold);
      pairs_[p] = pairs_.back();
      pairs_.pop_back();
    }
    result->setBody0Wrap(body0);
    result->setBody1Wrap(body1);
  }

  btScalar calculateTimeOfImpact(btCollisionObject*, btCollisionObject*, const btDispatcherInfo&,
                                 btManifoldResult*) override {
    return 1;  // no continuous collision detection
  }

  void getAllContactManifolds(btManifoldArray& manifolds) override {
    for (const TouchingPair& pair : pairs_) manifolds.push_back(pair.manifold);
  }

  struct CreateFunction final : public btCollisionAlgorithmCreateFunc {
    btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& info,
                                                   const btCollisionObjectWrapper* body0,
                                                   const btCollisionObjectWrapper* body1) override {
      void* memory = info.m_dispatcher1->allocateCollisionAlgorithm(sizeof(SphereSetAlgorithm));
      return new (memory) SphereSetAlgorithm(info, body0, body1);
    }
  };

 private:
  struct TouchingPair {
    int child_a, child_b;  // child_b -1: a wall
    btPersistentManifold* manifold;
    bool touching;  // within reach this step
  };

  // Adds the touch of child i of A and child j of B to the pair's manifold, through wrappers of
  // the two child spheres so that the contact callback sees each sphere's own shape.
  void add_point(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1, bool a_is_body0,
                 const btCollisionObjectWrapper* a, int i, const ChildSphere& sphere_a,
                 const btCollisionObjectWrapper* b, int j, const ChildSphere& sphere_b, const Touch& touch,
                 btManifoldResult* result) {
    TouchingPair* pair = nullptr;
    for (TouchingPair& p : pairs_)
      if (p.child_a == i && p.child_b == j) pair = &p;
    if (!pair) {
      pairs_.push_back({i, j, m_dispatcher->getNewManifold(body0->getCollisionObject(), body1->getCollisionObject()), false});
      pair = &pairs_.back();
    }
    pair->touching = true;
    const btCollisionObjectWrapper child_a(a, sphere_a.shape, a->getCollisionObject(), sphere_a.transform, -1, i);
    const btCollisionObjectWrapper child_b_sphere(b, sphere_b.shape, b->getCollisionObject(), sphere_b.transform, -1, j);
    const btCollisionObjectWrapper* child_b = j >= 0 ? &child_b_sphere : b;
    result->setPersistentManifold(pair->manifold);
    if (a_is_body0) {
      result->setBody0Wrap(&child_a);
      result->setBody1Wrap(child_b);
      result->setShapeIdentifiersA(-1, i);
      result->setShapeIdentifiersB(-1, j);
      result->addContactPoint(touch.normal_on_b, touch.point_on_b, touch.distance);
    } else {
      // B is body 0: the point on body 1 (the sphere) is the point on B moved by the distance.
      result->setBody0Wrap(child_b);
      result->setBody1Wrap(&child_a);
      result->setShapeIdentifiersA(-1, j);
      result->setShapeIdentifiersB(-1, i);
      result->addContactPoint(-touch.normal_on_b, touch.point_on_b + touch.normal_on_b * touch.distance, touch.distance);
    }
    result->refreshContactPoints();
  }

  std::vector<TouchingPair> pairs_;
};

}  // namespace

struct SphereSetAlgorithms::CreateFunctions {
  SphereSetAlgorithm::CreateFunction create;
};

SphereSetAlgorithms::SphereSetAlgorithms(btCollisionDispatcher& dispatcher)
    : functions_(std::make_unique<CreateFunctions>()) {
  const int compound = COMPOUND_SHAPE_PROXYTYPE;
  for (const int other : {COMPOUND_SHAPE_PROXYTYPE, SPHERE_SHAPE_PROXYTYPE, STATIC_PLANE_PROXYTYPE, BOX_SHAPE_PROXYTYPE}) {
    dispatcher.registerCollisionCreateFunc(compound, other, &functions_->create);
    dispatcher.registerCollisionCreateFunc(other, compound, &functions_->create);
  }
}

SphereSetAlgorithms::~SphereSetAlgorithms() = default;

}  // namespace shearbox::bullet
