#include "study/run_folder.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "report/subprocess.h"

namespace shearbox::report {
namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream stream(line);
  while (std::getline(stream, cell, separator)) cells.push_back(cell);
  return cells;
}

bool reads_non_finite(const std::string& cell) {
  return cell.find("nan") != std::string::npos || cell.find("inf") != std::string::npos;
}

}  // namespace

RunFolder read_run_folder(const std::filesystem::path& directory) {
  RunFolder folder;
  folder.directory = directory;
  const auto summary_path = directory / "summary.json";
  if (std::filesystem::exists(summary_path)) {
    folder.summary = nlohmann::json::parse(read_text(summary_path), nullptr, false);
    folder.has_summary = !folder.summary.is_discarded();
    if (!folder.has_summary) folder.summary = nullptr;
  }
  std::ifstream series(directory / "series.csv");
  std::string line;
  if (!std::getline(series, line)) return folder;
  const std::vector<std::string> header = split(line, ',');
  auto column = [&header](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<long>(i);
    return -1L;
  };
  const long stage = column("stage"), x_star = column("x_star"), z_star = column("z_star"), mu_b = column("mu_b");
  while (std::getline(series, line)) {
    const std::vector<std::string> cells = split(line, ',');
    ++folder.series_rows;
    for (const std::string& cell : cells) folder.series_has_nan = folder.series_has_nan || reads_non_finite(cell);
    if (stage < 0 || x_star < 0 || z_star < 0 || mu_b < 0 || cells.size() != header.size()) continue;
    if (cells[stage] != "shear") continue;
    folder.shear.x_star.push_back(std::strtod(cells[x_star].c_str(), nullptr));
    folder.shear.z_star.push_back(std::strtod(cells[z_star].c_str(), nullptr));
    folder.shear.mu_b.push_back(std::strtod(cells[mu_b].c_str(), nullptr));
  }
  return folder;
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
  ProcessOptions options;
  options.stdout_path = stream_base.string() + "stdout.txt";
  options.stderr_path = stream_base.string() + "stderr.txt";
  options.time_limit_s = request.time_limit_s;
  const ProcessResult process = run_process(argv, options);

  RunOutcome outcome;
  outcome.exit_code = process.exit_code;
  outcome.timed_out = process.timed_out;
  outcome.wall_time_s = process.wall_time_s;
  outcome.command = shell_command(argv);
  outcome.error_text = read_text(options.stderr_path);
  std::filesystem::create_directories(request.out);
  for (const char* name : {"stdout.txt", "stderr.txt"}) {
    std::error_code ignored;
    std::filesystem::rename(stream_base.string() + name, request.out / name, ignored);
  }
  outcome.folder = read_run_folder(request.out);
  return outcome;
}

double summary_number(const nlohmann::json& summary, const std::string& pointer) {
  if (!summary.is_object()) return NAN;
  const nlohmann::json::json_pointer where(pointer);
  if (!summary.contains(where)) return NAN;
  const nlohmann::json& value = summary.at(where);
  return value.is_number() ? value.get<double>() : NAN;
}

std::string shell_command(const std::vector<std::string>& argv) {
  std::string line;
  for (const std::string& argument : argv) {
    if (!line.empty()) line += ' ';
    const bool plain = !argument.empty() && argument.find_first_not_of(
                                                "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_./=:,+") ==
                                                std::string::npos;
    if (plain) {
      line += argument;
      continue;
    }
    line += '\'';
    for (const char c : argument) line += c == '\'' ? std::string("'\\''") : std::string(1, c);
    line += '\'';
  }
  return line;
}

}  // namespace shearbox::report
