// summary.json of a run: what ran, how fast, how well (names are a contract, README "Outputs").
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "protocol/direct_shear.h"
#include "core/engine.h"
#include "protocol/free_protocol.h"
#include "scene/scene_spec.h"

namespace shearbox::report {

nlohmann::json free_run_summary(const protocol::FreeRunResult& result, const protocol::Engine& engine,
                                const scene::SceneSpec& scene);

nlohmann::json direct_shear_summary(const protocol::DirectShearResult& result, const protocol::Engine& engine,
                                    const scene::SceneSpec& scene);

// Overlap / radius beyond which a summary flags the contact model as out of its range
// (summary.json "model_range", README "Outputs").
inline constexpr double kModelRangeOverlapRatio = 0.1;

// The stderr line for a summary whose model_range flags are set; empty when they are not.
std::string model_range_warning(const nlohmann::json& summary);

// summary.json in `directory`, written atomically; prints model_range_warning to stderr.
void write_summary(const std::string& directory, const nlohmann::json& summary);

}  // namespace shearbox::report
