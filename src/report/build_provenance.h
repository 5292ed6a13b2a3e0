// What summaries and `--version` say about the build: the commit of the sources, taken when the
// build runs (not when CMake configured), "-dirty" when the sources differed from it.
#pragma once

namespace shearbox::report {

// Defined in the build tree (cmake/write_git_commit.cmake), rewritten only when it changes.
const char* build_git_commit();

}  // namespace shearbox::report
