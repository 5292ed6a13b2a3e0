// The engines `--backend` can name, and how each is made from a world and a scene.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/engine.h"
#include "scene/scene_spec.h"

namespace shearbox::cli {

std::vector<std::string> backend_names();

// threads > 0 overrides the scene's thread count. Throws std::invalid_argument for an unknown name.
std::unique_ptr<protocol::Engine> make_engine(const std::string& backend, const protocol::WorldDefinition& world,
                                              const scene::SceneSpec& scene, int threads);

}  // namespace shearbox::cli
