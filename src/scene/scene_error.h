// SceneError: a bad input, named by the JSON pointer of the offending value and the reason.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace shearbox::scene {

struct SceneIssue {
  std::string pointer;  // RFC 6901 JSON pointer, e.g. "/materials/glass/youngs_modulus"; "" = root
  std::string reason;   // e.g. "must be > 0 (got -5)"
  // "/materials/glass/youngs_modulus: must be > 0 (got -5)"
  std::string text() const;
};

// Thrown by the parser after validating the whole scene: every issue found, in document order.
class SceneError : public std::runtime_error {
 public:
  explicit SceneError(std::vector<SceneIssue> issues);
  const std::vector<SceneIssue>& issues() const { return issues_; }

 private:
  std::vector<SceneIssue> issues_;
};

}  // namespace shearbox::scene
