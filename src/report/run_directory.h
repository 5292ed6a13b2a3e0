// The --out folder of a run and the rules for reusing it (README "Exit codes and outputs"):
//   finished    it holds summary.json with "interrupted": false
//   unfinished  it holds run output (series.csv, bodies.csv, walls.csv, checkpoint.json, vtk/,
//               or a summary that is interrupted or unreadable) but is not finished
//   empty       neither (a new folder, or one with other files only)
// `shearbox run` refuses a finished folder without --force and an unfinished one without
// --resume or --force; --force clears the run's own files (and only those) first.
#pragma once

#include <string>

namespace shearbox::report {

enum class RunFolderState { empty, unfinished, finished };

RunFolderState run_folder_state(const std::string& directory);

// Removes the files a run writes into `directory` (the names above and their .tmp files);
// other files stay.
void clear_run_files(const std::string& directory);

inline constexpr const char* kCheckpointFile = "checkpoint.json";
inline constexpr const char* kSummaryFile = "summary.json";

}  // namespace shearbox::report
