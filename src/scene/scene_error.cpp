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

std::string SceneIssue::text() const { return (pointer.empty() ? "(root)" : pointer) + ": " + reason; }

SceneError::SceneError(std::vector<SceneIssue> issues)
    : std::runtime_error(join_issues(issues)), issues_(std::move(issues)) {}

}  // namespace shearbox::scene
