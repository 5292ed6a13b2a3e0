// `--set POINTER=VALUE` texts as scene overrides (scene::parse_override each): the run command's
// options and a study's members' set arguments alike.
#pragma once

#include <string>
#include <vector>

#include "scene/scene_parser.h"
#include "scene/scene_spec.h"

namespace shearbox::study {

std::vector<scene::Override> scene_overrides(const std::vector<std::string>& texts);

// The scene of a study command (compare, tradeoff, stress) with its overrides; throws
// std::invalid_argument naming the command when its protocol is not direct_shear.
scene::SceneSpec load_direct_shear_scene(const std::string& command, const std::string& path,
                                         const std::vector<std::string>& overrides);

}  // namespace shearbox::study
