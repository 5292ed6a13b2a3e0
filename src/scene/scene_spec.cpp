#include "scene/scene_spec.h"

#include <algorithm>

namespace shearbox::scene {

namespace {

// The element of `items` whose name is `name`, or nullptr.
template <typename T>
const T* find_by_name(const std::vector<T>& items, const std::string& name) {
  const auto found = std::find_if(items.begin(), items.end(), [&](const T& item) { return item.name == name; });
  return found == items.end() ? nullptr : &*found;
}

}  // namespace

const Material* SceneSpec::find_material(const std::string& name) const { return find_by_name(materials, name); }

const ClumpTemplate* SceneSpec::find_template(const std::string& name) const {
  return find_by_name(clump_templates, name);
}

const Interaction* SceneSpec::find_interaction(const std::string& a, const std::string& b) const {
  const auto found = std::find_if(interactions.begin(), interactions.end(), [&](const Interaction& interaction) {
    return (interaction.material_a == a && interaction.material_b == b) ||
           (interaction.material_a == b && interaction.material_b == a);
  });
  return found == interactions.end() ? nullptr : &*found;
}

}  // namespace shearbox::scene
