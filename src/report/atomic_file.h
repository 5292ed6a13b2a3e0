// Files that are never half-written: content goes to PATH.tmp, is written out to the disk
// (fsync), then renamed over PATH, and the folder's entry is synced too. A crash at any moment
// leaves either the old file or the new one (and perhaps a stray PATH.tmp), never a mix.
#pragma once

#include <string>

namespace shearbox::report {

// Throws std::runtime_error naming the path on failure.
void write_file_atomically(const std::string& path, const std::string& content);

// Checks, before any work, that write_file_atomically(path, ...) can create its PATH.tmp (the
// folder exists and is writable, PATH is not a folder): creates it and removes it again. Throws
// std::invalid_argument naming `option` and the reason.
void check_writable(const std::string& path, const std::string& option);

}  // namespace shearbox::report
