#include "study/csv_table.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace shearbox::study {
namespace {

std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"' && cell.empty()) {
      quoted = true;
    } else if (c == ',') {
      cells.push_back(std::move(cell));
      cell.clear();
    } else {
      cell += c;
    }
  }
  // A trailing comma leaves no empty last cell, as std::getline splitting did.
  if (!cell.empty() || quoted) cells.push_back(std::move(cell));
  return cells;
}

}  // namespace

std::optional<std::size_t> CsvTable::column(std::string_view name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  return std::nullopt;
}

std::size_t CsvTable::required_column(std::string_view name) const {
  if (const auto index = column(name)) return *index;
  throw std::runtime_error(path.string() + ": no column \"" + std::string(name) + "\"");
}

CsvTable read_csv(const std::filesystem::path& path) {
  CsvTable table;
  table.path = path;
  std::ifstream file(path);
  std::string line;
  if (!std::getline(file, line)) return table;
  table.header = split_cells(line);
  while (std::getline(file, line)) table.rows.push_back(split_cells(line));
  return table;
}

double csv_number(const std::string& cell) {
  char* end = nullptr;
  const double value = std::strtod(cell.c_str(), &end);
  return end == cell.c_str() ? NAN : value;
}

}  // namespace shearbox::study
