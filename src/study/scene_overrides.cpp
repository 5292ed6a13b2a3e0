#include "study/scene_overrides.h"

#include <stdexcept>

namespace shearbox::study {

std::vector<scene::Override> scene_overrides(const std::vector<std::string>& texts) {
  std::vector<scene::Override> overrides;
  overrides.reserve(texts.size());
  for (const auto& text : texts) overrides.push_back(scene::parse_override(text));
  return overrides;
}

scene::SceneSpec load_direct_shear_scene(const std::string& command, const std::string& path,
                                         const std::vector<std::string>& overrides) {
  scene::SceneSpec scene = scene::load_scene(path, scene_overrides(overrides));
  if (scene.protocol.type != scene::ProtocolType::direct_shear)
    throw std::invalid_argument(command + ": " + path + ": /protocol/type must be \"direct_shear\"");
  return scene;
}

}  // namespace shearbox::study
