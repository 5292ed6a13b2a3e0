// The engines `--backend` can name, and how each is made from a world and a scene.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "core/engine.h"
#include "scene/scene_spec.h"
#include "study/run_folder.h"

namespace shearbox::cli {

std::vector<std::string> backend_names();

// Adds `--backends A,B,...` to a command (compare, tradeoff, stress; `run` has the single-engine
// `--backend`): CLI11 splits the list at commas and checks each name against backend_names()
// ("--backends: unknown backend 'X' (known: ...)", exit 2).
CLI::Option* add_backends_option(CLI::App& command, std::vector<std::string>& backends, const std::string& description);

// Throws std::invalid_argument naming --backends when a name is given twice.
void check_distinct_backends(const std::vector<std::string>& backends);

// The backend that is a separate program (study/run_folder.h); make_engine refuses it.
using study::kLiggghtsBackend;

// threads > 0 overrides the scene's thread count. Throws std::invalid_argument for an unknown name.
std::unique_ptr<protocol::Engine> make_engine(const std::string& backend, const protocol::WorldDefinition& world,
                                              const scene::SceneSpec& scene, int threads);

}  // namespace shearbox::cli
