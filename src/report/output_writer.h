// Writes a run's records as it goes: series.csv (direct_shear), bodies.csv (output.bodies) and
// walls.csv (output.walls), and one progress line on stderr when stderr is a terminal.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "protocol/run_observer.h"
#include "protocol/world_builder.h"
#include "report/csv_writer.h"
#include "report/vtk_writer.h"
#include "scene/scene_spec.h"

namespace shearbox::report {

// How far a run's files had got at a checkpoint; a resumed run cuts them back to this and
// appends, so its files end up as those of a run never stopped.
struct OutputMark {
  std::int64_t records = 0;  // engine records written (bodies.csv, walls.csv rows, VTK numbering)
  struct File {
    std::string name;          // in the folder
    std::uintmax_t bytes = 0;  // its length
    std::uint64_t hash = 0;    // scene::ContentHash of those bytes
  };
  std::vector<File> files;
};

// The columns of series.csv (README "Outputs"), for every backend's writer.
const std::vector<std::string>& series_columns();

class OutputWriter final : public protocol::RunObserver {
 public:
  // With `resume`, continues the files of an earlier run of the same scene from that mark.
  OutputWriter(const std::string& directory, const scene::SceneSpec& scene, const protocol::WorldDefinition& built,
               const OutputMark* resume = nullptr);

  // The files' lengths and hashes now, synced to disk first (every row is flushed as it is
  // written; a checkpoint must not count bytes a power cut could lose).
  OutputMark mark();

  void record(const protocol::Engine& engine) override;
  void progress(const std::string& stage, double fraction_done, const protocol::Engine& engine) override;
  void series(const protocol::ShearSeriesRecord& record) override;
  bool stop_requested() const override { return stop_flag_ && stop_flag_->load() != 0; }
  // VTK files every `every` records (the first and last records included).
  void enable_vtk(bool contacts, int every);
  // The flag an interrupt sets (non-zero: stop).
  void set_stop_flag(const std::atomic<int>* flag) { stop_flag_ = flag; }
  // Ends the progress line.
  void finish();

 private:
  std::string directory_;
  const protocol::WorldDefinition& built_;
  std::vector<std::pair<std::string, CsvWriter*>> files_;  // the CSV files this run writes, by name
  std::unique_ptr<CsvWriter> series_;
  std::unique_ptr<CsvWriter> bodies_;
  std::unique_ptr<CsvWriter> walls_;
  std::unique_ptr<VtkWriter> vtk_;
  int vtk_every_ = 1;
  std::int64_t records_ = 0;
  bool terminal_ = false;
  const std::atomic<int>* stop_flag_ = nullptr;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_progress_{};
  std::int64_t start_steps_ = -1;
  std::string stage_;
  double shear_displacement_ = 0.0;  // m, of the last series record
};

}  // namespace shearbox::report
