// SceneSpec -> WorldDefinition: the part of compiling a scene that every backend shares.
// Materials and interactions become indices, clumps get their mass properties from src/clump
// (computed once per template in template units, then scaled by D^3 and D^5), explicit bodies
// are placed, and generated particles are inserted at random without overlap.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "clump/clump_template.h"
#include "core/engine.h"
#include "scene/scene_spec.h"

namespace shearbox::protocol {

// The scene's view of a body: its template origin and template orientation.
struct TemplatePose {
  Eigen::Vector3d position;        // m, template origin
  Eigen::Quaterniond orientation;  // template -> space
};
// From the body's shape (its template) and scale, at its centre of mass and orientation now.
TemplatePose template_pose(const BodyDefinition& body, const Eigen::Vector3d& centre_of_mass,
                           const Eigen::Quaterniond& body_orientation);

// Makes the bodies of a scene: one clump (or single sphere, template "sphere") of diameter D.
// Mass properties are computed once per template at D = 1 and density 1, then scaled.
class BodyFactory {
 public:
  explicit BodyFactory(const scene::SceneSpec& scene);

  // A body at rest with its template origin at `position` (m) and the template frame turned by
  // `orientation` (template -> space); it shares its template's shape with the factory's others.
  BodyDefinition make(const std::string& template_name, double diameter, int material, double density,
                      const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation) const;
  // Largest distance from the template origin to a point of the body, for D = 1.
  double unit_bounding_radius(const std::string& template_name) const;
  // Volume of the body for D = 1 (the union of its spheres).
  double unit_volume(const std::string& template_name) const;

 private:
  struct UnitShape {
    clump::ClumpShape shape;  // D = 1, density 1
    std::shared_ptr<const ShapeDefinition> spheres;  // the bodies' shared shape, at D = 1
    double bounding_radius = 0.0;
  };
  const UnitShape& unit_shape(const std::string& template_name) const;
  std::vector<std::pair<std::string, UnitShape>> shapes_;
};

// Materials, interactions, explicit bodies and scene walls. Particles are not inserted.
WorldDefinition build_world(const scene::SceneSpec& scene);

// Appends bodies given in the scene's schema (the scene's, or a state file's).
void add_bodies(const scene::SceneSpec& scene, const std::vector<scene::Body>& bodies, WorldDefinition& world);

// The engine's bodies in the scene's schema (template origin and frame), for state files.
std::vector<scene::Body> scene_bodies(const Engine& engine, const WorldDefinition& world);

// Inserts the population scene.particles[population] at random without overlap inside
// `region` = {min, max} (m), avoiding the spheres already in `world`. The bodies are defined at
// full size but placed as they are at size_factor (the growth stage inserts at half size; the
// engine's set_size_scale(size_factor) shrinks them alike). Deterministic in `random`: all sizes
// are drawn first, then orientations and positions. Throws std::invalid_argument naming
// /particles/N when the particles do not fit.
void insert_population(const scene::SceneSpec& scene, std::size_t population,
                       const std::array<Eigen::Vector3d, 2>& region, double size_factor, clump::Random& random,
                       WorldDefinition& world);

// Index of a material in world.materials (scene order), or throws.
int material_index(const scene::SceneSpec& scene, const std::string& name);

}  // namespace shearbox::protocol
