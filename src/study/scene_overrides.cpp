#include "study/scene_overrides.h"

namespace shearbox::study {

std::vector<scene::Override> scene_overrides(const std::vector<std::string>& texts) {
  std::vector<scene::Override> overrides;
  overrides.reserve(texts.size());
  for (const auto& text : texts) overrides.push_back(scene::parse_override(text));
  return overrides;
}

}  // namespace shearbox::study
