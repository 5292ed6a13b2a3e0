// Files that are never half-written: content goes to PATH.tmp, is flushed, then renamed.
#pragma once

#include <string>

namespace shearbox::report {

// Throws std::runtime_error naming the path on failure.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace shearbox::report
