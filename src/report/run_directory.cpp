#include "report/run_directory.h"

#include <array>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace shearbox::report {
namespace {

namespace fs = std::filesystem;

// Every name a run writes into its folder (vtk/ is a folder).
constexpr std::array<const char*, 6> kRunFiles{kSummaryFile, "series.csv", "bodies.csv", "walls.csv",
                                               kCheckpointFile, "vtk"};

// summary.json says the run finished; an unreadable one (cut, not JSON, no such key) does not.
bool summary_says_finished(const fs::path& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  const nlohmann::json summary = nlohmann::json::parse(text.str(), nullptr, false);
  if (summary.is_discarded() || !summary.is_object()) return false;
  const auto interrupted = summary.find("interrupted");
  return interrupted != summary.end() && interrupted->is_boolean() && !interrupted->get<bool>();
}

}  // namespace

RunFolderState run_folder_state(const std::string& directory) {
  const fs::path folder(directory);
  if (fs::exists(folder / kSummaryFile) && summary_says_finished(folder / kSummaryFile))
    return RunFolderState::finished;
  for (const char* name : kRunFiles)
    if (fs::exists(folder / name)) return RunFolderState::unfinished;
  return RunFolderState::empty;
}

void clear_run_files(const std::string& directory) {
  const fs::path folder(directory);
  for (const char* name : kRunFiles) {
    fs::remove_all(folder / name);
    fs::remove(folder / (std::string(name) + ".tmp"));
  }
}

}  // namespace shearbox::report
