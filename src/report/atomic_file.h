// Files that are never half-written: content goes to PATH.tmp, is written out to the disk
// (fsync), then renamed over PATH, and the folder's entry is synced too. A crash at any moment
// leaves either the old file or the new one (and perhaps a stray PATH.tmp), never a mix.
#pragma once

#include <string>

namespace shearbox::report {

// Throws std::runtime_error naming the path on failure.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace shearbox::report
