// The elementary cases (protocol/elementary_cases.h) of a backend with a scene's numerics: run in
// the process by the caller that can build engines (the CLI, cli/elementary_runner.h), and handed
// to compare and stress as a function, so the study layer starts no engine itself.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "protocol/elementary_cases.h"
#include "scene/scene_spec.h"

namespace shearbox::study {

using ElementaryRunner = std::function<std::vector<protocol::ElementaryResult>(
    const std::string& backend, const scene::SceneSpec& scene, const protocol::ElementaryParameters& parameters)>;

}  // namespace shearbox::study
