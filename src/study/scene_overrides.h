// `--set POINTER=VALUE` texts as scene overrides (scene::parse_override each): the run command's
// options and a study's members' set arguments alike.
#pragma once

#include <string>
#include <vector>

#include "scene/scene_parser.h"

namespace shearbox::study {

std::vector<scene::Override> scene_overrides(const std::vector<std::string>& texts);

}  // namespace shearbox::study
