// The engines `--backend` can name, and how each is made from a world and a scene.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/engine.h"
#include "scene/scene_spec.h"

namespace shearbox::cli {

std::vector<std::string> backend_names();

// The backend that is a separate program (adapters/liggghts): `shearbox run` hands it the whole
// run; it has no in-process Engine, so make_engine refuses it (the elementary cases, a shared packing).
inline constexpr const char* kLiggghtsBackend = "liggghts";

// threads > 0 overrides the scene's thread count. Throws std::invalid_argument for an unknown name.
std::unique_ptr<protocol::Engine> make_engine(const std::string& backend, const protocol::WorldDefinition& world,
                                              const scene::SceneSpec& scene, int threads);

}  // namespace shearbox::cli
