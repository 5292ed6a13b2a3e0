#include "scene/scene_error.h"

#include <utility>

namespace shearbox::scene {

namespace {

// what(): one issue a line.
std::string join_issues(const std::vector<SceneIssue>& issues) {
  std::string text;
  for (const auto& issue : issues) {
    if (!text.empty()) text += '\n';
    text += issue.text();
  }
  return text;
}

}  // namespace

std::string SceneIssue::text() const {
  // Appended piece by piece: g++ 12 warns (-Wrestrict, a false positive) on the one-line sum.
  std::string text = pointer.empty() ? std::string("(root)") : pointer;
  text.append(": ").append(reason);
  return text;
}

SceneError::SceneError(std::vector<SceneIssue> issues)
    : std::runtime_error(join_issues(issues)), issues_(std::move(issues)) {}

}  // namespace shearbox::scene
