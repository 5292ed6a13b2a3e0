#include "study/run_folder.h"

#include <fstream>
#include <sstream>

#include "report/subprocess.h"
#include "study/csv_table.h"
#include "study/process_pool.h"
#include "study/run_directory.h"

namespace shearbox::study {
namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

bool reads_non_finite(const std::string& cell) {
  return cell.find("nan") != std::string::npos || cell.find("inf") != std::string::npos;
}

// The shear curve of a series table (its complete rows with stage "shear").
report::ShearCurve shear_curve_of(const CsvTable& series) {
  report::ShearCurve curve;
  const auto stage = series.column("stage"), x_star = series.column("x_star"), z_star = series.column("z_star"),
             mu_b = series.column("mu_b");
  if (!stage || !x_star || !z_star || !mu_b) return curve;
  for (const auto& cells : series.rows) {
    if (!series.complete(cells) || cells[*stage] != "shear") continue;
    curve.x_star.push_back(csv_number(cells[*x_star]));
    curve.z_star.push_back(csv_number(cells[*z_star]));
    curve.mu_b.push_back(csv_number(cells[*mu_b]));
  }
  return curve;
}

}  // namespace

std::optional<report::RunSummary> read_summary(const std::filesystem::path& directory) {
  const auto path = directory / kSummaryFile;
  if (!std::filesystem::exists(path)) return std::nullopt;
  const nlohmann::json json = nlohmann::json::parse(read_text(path), nullptr, false);
  if (json.is_discarded() || !json.is_object()) return std::nullopt;
  return report::parse_run_summary(json);
}

bool run_finished(const std::filesystem::path& directory) {
  const std::optional<report::RunSummary> summary = read_summary(directory);
  return summary && summary->finished();
}

report::ShearCurve read_shear_curve(const std::filesystem::path& directory) {
  return shear_curve_of(read_csv(directory / "series.csv"));
}

RunFolder read_run_folder(const std::filesystem::path& directory) {
  RunFolder folder;
  folder.directory = directory;
  folder.summary = read_summary(directory);
  const CsvTable series = read_csv(directory / "series.csv");
  folder.series_rows = static_cast<std::int64_t>(series.rows.size());
  for (const auto& cells : series.rows)
    for (const std::string& cell : cells) folder.series_has_nan = folder.series_has_nan || reads_non_finite(cell);
  folder.shear = shear_curve_of(series);
  return folder;
}

std::vector<std::string> threads_arguments(int threads) {
  if (threads <= 0) return {};
  return {"--threads", std::to_string(threads)};
}

void append_run_options(std::vector<std::string>& argv, int threads, const std::vector<std::string>& overrides) {
  const std::vector<std::string> thread_options = threads_arguments(threads);
  argv.insert(argv.end(), thread_options.begin(), thread_options.end());
  for (const std::string& set : overrides) argv.insert(argv.end(), {"--set", set});
}

RunOutcome run_shearbox(const RunRequest& request) {
  std::vector<std::string> argv{request.executable.string(), "run",   request.scene, "--backend",
                                request.backend,             "--out", request.out.string(), "--force"};
  for (const std::string& set : request.overrides) {
    argv.push_back("--set");
    argv.push_back(set);
  }
  argv.insert(argv.end(), request.arguments.begin(), request.arguments.end());
  // The run's own files go in OUT; its streams beside them (--force clears OUT before it starts,
  // so they are written to the parent first and moved in afterwards).
  std::filesystem::create_directories(request.out.parent_path().empty() ? "." : request.out.parent_path());
  const std::filesystem::path stream_base = request.out.string() + ".";
  report::ProcessOptions options;
  options.stdout_path = stream_base.string() + "stdout.txt";
  options.stderr_path = stream_base.string() + "stderr.txt";
  options.time_limit_s = request.time_limit_s;
  report::ProcessResult process;
  run_pool({{"", argv, options}}, 1, nullptr,
           {nullptr, [&process](std::size_t, const report::ProcessResult& result) { process = result; }});

  RunOutcome outcome;
  outcome.exit_code = process.exit_code;
  outcome.timed_out = process.timed_out;
  outcome.wall_time_s = process.wall_time_s;
  outcome.command = report::shell_command(argv);
  outcome.error_text = read_text(options.stderr_path);
  std::filesystem::create_directories(request.out);
  for (const char* name : {"stdout.txt", "stderr.txt"}) {
    std::error_code ignored;
    std::filesystem::rename(stream_base.string() + name, request.out / name, ignored);
  }
  outcome.folder = read_run_folder(request.out);
  return outcome;
}

}  // namespace shearbox::study
