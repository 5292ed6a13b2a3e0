// The elementary cases (protocol/elementary_cases.h) on a named backend with a scene's numerics,
// one thread: shared by compare and stress.
#pragma once

#include <string>
#include <vector>

#include "protocol/elementary_cases.h"
#include "scene/scene_spec.h"

namespace shearbox::cli {

std::vector<protocol::ElementaryResult> run_elementary_cases_on(const std::string& backend,
                                                                const scene::SceneSpec& scene,
                                                                const protocol::ElementaryParameters& parameters);

}  // namespace shearbox::cli
