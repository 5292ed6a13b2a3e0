#include "study/run_directory.h"

#include "study/run_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "scene/json_reader.h"
#include "scene/scene_error.h"

namespace shearbox::study {
namespace {

namespace fs = std::filesystem;

// Every name a run writes into its folder (vtk/ is a folder).
constexpr std::array<const char*, 6> kRunFiles{kSummaryFile, "series.csv", "bodies.csv", "walls.csv",
                                               kCheckpointFile, "vtk"};

// The names the VTK writer gives its files in vtk/ (report/vtk_writer.cpp), and their .tmp.
bool written_by_vtk_writer(const std::string& name) {
  static const std::regex kNames(R"(((particles|walls|contacts)_[0-9]{5}\.vtk|run\.pvd)(\.tmp)?)");
  return std::regex_match(name, kNames);
}

// Removes vtk/'s run files, then vtk/ if nothing else is in it (a user's own file keeps it).
void clear_vtk_folder(const fs::path& vtk) {
  if (!fs::is_directory(vtk)) {
    fs::remove(vtk);
    return;
  }
  std::vector<fs::path> written;
  for (const auto& entry : fs::directory_iterator(vtk))
    if (entry.is_regular_file() && written_by_vtk_writer(entry.path().filename().string())) written.push_back(entry.path());
  for (const auto& path : written) fs::remove(path);
  if (fs::is_empty(vtk)) fs::remove(vtk);
}

// The pid written into a lock file by its holder ("unknown" if unreadable).
std::string holder_pid(int file) {
  char text[32] = {};
  const ssize_t n = ::pread(file, text, sizeof(text) - 1, 0);
  std::string pid(text, n > 0 ? static_cast<std::size_t>(n) : 0);
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid.empty() ? std::string("unknown") : pid;
}


// The checkpoint of an unfinished run in the folder, checked against this run; nullopt (the run
// restarts, as said on stderr) when the run stopped before its first checkpoint.
std::optional<report::RunCheckpoint> checkpoint_to_resume(const OutFolderRequest& options, const std::string& hash) {
  const std::string path = options.directory + "/" + kCheckpointFile;
  if (!std::filesystem::exists(path)) {
    std::fprintf(stderr, "--resume: %s holds no checkpoint: the run restarts from the beginning\n",
                 options.directory.c_str());
    return std::nullopt;
  }
  report::RunCheckpoint checkpoint;
  try {
    checkpoint = report::parse_run_checkpoint(scene::read_text_file(path, "checkpoint"));
  } catch (const scene::SceneError& error) {
    std::string reasons;
    for (const auto& issue : error.issues()) reasons += "\n  " + issue.text();
    throw std::invalid_argument("--resume: " + path + " is not a readable checkpoint (pass --force to start afresh):" +
                                reasons);
  }
  if (checkpoint.scene_hash != hash)
    throw std::invalid_argument("--resume: " + path + " is of another scene (scene_hash " + checkpoint.scene_hash +
                                ", this one " + hash + "; the same file and --set options are needed), or pass --force");
  if (checkpoint.backend != options.backend)
    throw std::invalid_argument("--resume: " + path + " is of the " + checkpoint.backend + " backend, not " +
                                options.backend + "; pass --backend " + checkpoint.backend + " or --force");
  if (checkpoint.from_state != options.from_state)
    throw std::invalid_argument(std::string("--resume: the run in ") + options.directory +
                                (checkpoint.from_state ? " sheared a packing from --from-state; pass it again"
                                                       : " grew its own packing; drop --from-state") +
                                ", or pass --force");
  if (options.vtk)
    throw std::invalid_argument("--resume: the VTK series is not continued by a checkpoint; drop --vtk, or pass --force");
  if (!options.exact_resume)
    std::fprintf(stderr, "--resume: the %s backend continues only approximately (its contact impulses are not in the "
                 "checkpoint)\n", options.backend.c_str());
  return checkpoint;
}

}  // namespace

RunFolderState run_folder_state(const std::string& directory) {
  const fs::path folder(directory);
  if (run_finished(folder)) return RunFolderState::finished;
  for (const char* name : kRunFiles)
    if (fs::exists(folder / name)) return RunFolderState::unfinished;
  return RunFolderState::empty;
}

void clear_run_files(const std::string& directory) {
  const fs::path folder(directory);
  for (const char* name : kRunFiles) {
    if (std::string(name) == "vtk")
      clear_vtk_folder(folder / name);
    else
      fs::remove(folder / name);
    fs::remove(folder / (std::string(name) + ".tmp"));
  }
}

RunFolderLock::RunFolderLock(const std::string& directory, const std::string& what) {
  fs::create_directories(directory);
  const std::string path = (fs::path(directory) / kLockFile).string();
  file_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (file_ < 0)
    throw std::invalid_argument(what + " " + directory + ": cannot open " + path + ": " + std::strerror(errno));
  if (::flock(file_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    const std::string pid = holder_pid(file_);
    ::close(file_);
    file_ = -1;
    if (error == EWOULDBLOCK)
      throw std::invalid_argument(what + " " + directory + ": another shearbox (pid " + pid +
                                  ") is writing into it; wait for it to end or stop it, then rerun");
    throw std::invalid_argument(what + " " + directory + ": cannot lock " + path + ": " + std::strerror(error));
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(file_, 0) != 0 || ::pwrite(file_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    const std::string reason = std::strerror(errno);
    ::close(file_);
    throw std::invalid_argument(what + " " + directory + ": cannot write " + path + ": " + reason);
  }
}

RunFolderLock::~RunFolderLock() {
  if (file_ >= 0) ::close(file_);  // closing the last descriptor releases the lock
}

bool run_folder_locked(const std::string& directory) {
  const std::string path = (fs::path(directory) / kLockFile).string();
  const int file = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (file < 0) return false;
  const bool locked = ::flock(file, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(file);
  return locked;
}

std::unique_ptr<RunFolderLock> prepare_out_directory(const OutFolderRequest& options, const std::string& scene_hash,
                                                     std::optional<report::RunCheckpoint>& resume) {
  const std::string& out = options.directory;
  auto lock = std::make_unique<RunFolderLock>(out, "--out");
  switch (run_folder_state(out)) {
    case RunFolderState::finished:
      if (options.resume) {
        std::fprintf(stderr, "--resume: %s holds a finished run; nothing to do\n", out.c_str());
        return nullptr;
      }
      if (!options.force)
        throw std::invalid_argument("--out " + out + ": holds a finished run (summary.json); pass --force to overwrite it");
      clear_run_files(out);
      break;
    case RunFolderState::unfinished:
      if (options.resume) {
        resume = checkpoint_to_resume(options, scene_hash);
        if (!resume) clear_run_files(out);
      } else if (options.force) {
        clear_run_files(out);
      } else {
        throw std::invalid_argument("--out " + out + ": holds an unfinished run (no summary.json, or one of an "
                                    "interrupted run); pass --resume to continue it or --force to start afresh");
      }
      break;
    case RunFolderState::empty:
      if (options.resume) std::fprintf(stderr, "--resume: %s holds no run: starting one\n", out.c_str());
      break;
  }
  return lock;
}

}  // namespace shearbox::study
