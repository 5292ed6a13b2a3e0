// The world definition's bodies (core/engine.h): a body's spheres are its shape's times its
// scale, shared by the bodies of a template, and a body no engine can build is refused by both,
// naming it, before anything is built.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "bullet/bullet_engine.h"
#include "dem/dem_engine.h"
#include "dem_test_worlds.h"
#include "protocol/world_builder.h"
#include "scene/scene_parser.h"

namespace shearbox {
namespace {

protocol::WorldDefinition two_spheres() {
  protocol::WorldDefinition world;
  world.materials = {dem::testing::elastic_material()};
  world.interactions = {dem::testing::interaction(0, 0, 0.5, 0.5)};
  world.bodies = {dem::testing::sphere(0.01, 2500.0, 0, Eigen::Vector3d::Zero()),
                  dem::testing::sphere(0.01, 2500.0, 0, Eigen::Vector3d(0.05, 0.0, 0.0))};
  return world;
}

// Both engines refuse the body and name it: `what` must be in the message.
void expect_refused(const protocol::WorldDefinition& world, const std::string& what) {
  for (const bool bullet : {false, true}) {
    try {
      if (bullet)
        bullet::BulletEngine(world, scene::BulletNumerics{});
      else
        dem::DemEngine(world, dem::testing::numerics());
      ADD_FAILURE() << (bullet ? "Bullet" : "DEM") << " built a world it should refuse (" << what << ")";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  }
}

TEST(WorldDefinition, ABodyNoEngineCanBuildIsRefusedNamingIt) {
  protocol::WorldDefinition no_shape = two_spheres();
  no_shape.bodies[1].shape = nullptr;
  expect_refused(no_shape, "body 1: needs as many sphere offsets as radii");
  protocol::WorldDefinition mismatched = two_spheres();
  mismatched.bodies[1].set_spheres({Eigen::Vector3d::Zero()}, {0.01, 0.005});
  expect_refused(mismatched, "body 1: needs as many sphere offsets as radii");
  protocol::WorldDefinition no_scale = two_spheres();
  no_scale.bodies[0].scale = 0.0;
  expect_refused(no_scale, "body 0: its scale must be > 0");
  protocol::WorldDefinition massless = two_spheres();
  massless.bodies[1].mass = 0.0;
  expect_refused(massless, "body 1: mass must be > 0");
}

// A scene's particles share their template's one shape (the memory of a world is its templates
// and a scale a body), and each sphere is the shape's times the body's diameter.
TEST(WorldDefinition, TheBodiesOfATemplateShareItsShape) {
  const scene::SceneSpec scene = scene::load_scene(SHEARBOX_SOURCE_DIR "/scenes/pour.json");
  protocol::WorldDefinition world = protocol::build_world(scene);
  clump::Random random(scene.seed);
  const auto& region = *scene.particles.front().insertion_region;
  protocol::insert_population(scene, 0, {Eigen::Vector3d(region[0][0], region[0][1], region[0][2]),
                                         Eigen::Vector3d(region[1][0], region[1][1], region[1][2])},
                              1.0, random, world);
  ASSERT_GT(world.bodies.size(), 10u);
  const auto& first = world.bodies.front();
  for (const auto& body : world.bodies) {
    EXPECT_EQ(body.shape.get(), first.shape.get()) << "one shape for the template";
    for (std::size_t s = 0; s < body.sphere_count(); ++s) {
      EXPECT_EQ(body.sphere_radius(s), body.shape->sphere_radii[s] * body.scale);
      EXPECT_GT(body.sphere_radius(s), 0.0);
    }
  }
  EXPECT_NE(world.bodies[0].scale, world.bodies[1].scale) << "the pour draws its diameters";
}

}  // namespace
}  // namespace shearbox
