// The --out folder of a run and the rules for reusing it (README "Exit codes and outputs"):
//   finished    it holds summary.json with "interrupted": false
//   unfinished  it holds run output (series.csv, bodies.csv, walls.csv, checkpoint.json, vtk/,
//               or a summary that is interrupted or unreadable) but is not finished
//   empty       neither (a new folder, or one with other files only)
// `shearbox run` refuses a finished folder without --force and an unfinished one without
// --resume or --force; --force clears the run's own files (and only those) first.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "report/run_checkpoint.h"

namespace shearbox::study {

// One writer per run folder: an exclusive flock(2) on DIR/run.lock, held while the object lives
// (the kernel drops it when the process ends, however it ends). The holder writes its pid into
// the file so a refused second run can name it. The file itself stays: removing it would let a
// third process lock a new inode while the second still holds the old one.
class RunFolderLock {
 public:
  // Creates `directory` if needed and takes the lock; throws std::invalid_argument naming the
  // folder and the holder's pid when another process holds it (`what` names the option, "--out").
  RunFolderLock(const std::string& directory, const std::string& what);
  ~RunFolderLock();
  RunFolderLock(const RunFolderLock&) = delete;
  RunFolderLock& operator=(const RunFolderLock&) = delete;

 private:
  int file_ = -1;
};

// True when a live process holds the folder's lock (a sweep's member still running).
bool run_folder_locked(const std::string& directory);

inline constexpr const char* kLockFile = "run.lock";

enum class RunFolderState { empty, unfinished, finished };

RunFolderState run_folder_state(const std::string& directory);

// Removes the files a run writes into `directory` (the names above and their .tmp files; in vtk/
// only the files the VTK writer names, and vtk/ itself only when that leaves it empty); other
// files stay.
void clear_run_files(const std::string& directory);

inline constexpr const char* kCheckpointFile = "checkpoint.json";

struct OutFolderRequest {
  std::string directory;     // --out
  bool force = false;        // --force
  bool resume = false;       // --resume
  std::string backend;       // --backend of this run
  bool from_state = false;   // --from-state given
  bool vtk = false;          // --vtk or --vtk-contacts
  bool exact_resume = false; // the engine's EngineCapabilities::exact_resume
};

// Locks the folder (one writer per folder, to the process's end: a second run, --resume or
// --force on a live run's folder is refused naming the holder), then what it holds decides
// whether the run goes ahead (afresh: the run's own files cleared), continues from the checkpoint
// put in `resume`, or is refused (std::invalid_argument naming --out or --resume and the reason).
// Returns the lock, or nullptr when there is nothing to do (--resume on a finished run).
std::unique_ptr<RunFolderLock> prepare_out_directory(const OutFolderRequest& request, const std::string& scene_hash,
                                                     std::optional<report::RunCheckpoint>& resume);

inline constexpr const char* kSummaryFile = "summary.json";

}  // namespace shearbox::study
