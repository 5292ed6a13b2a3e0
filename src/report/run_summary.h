// summary.json of a run: what ran, how fast, how well (names are a contract, README "Outputs").
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "protocol/direct_shear.h"
#include "protocol/engine.h"
#include "protocol/free_protocol.h"
#include "scene/scene_spec.h"

namespace shearbox::report {

nlohmann::json free_run_summary(const protocol::FreeRunResult& result, const protocol::Engine& engine,
                                const scene::SceneSpec& scene);

nlohmann::json direct_shear_summary(const protocol::DirectShearResult& result, const protocol::Engine& engine,
                                    const scene::SceneSpec& scene);

// summary.json in `directory`, written atomically.
void write_summary(const std::string& directory, const nlohmann::json& summary);

}  // namespace shearbox::report
