// The one CSV reader: what the run folders' series.csv and a sweep's table.csv hold, read back
// (report/csv_writer.h writes them).
//
// The first line is the header. Cells are split at commas; a cell that starts with a double quote
// runs to the closing quote and may hold commas and doubled quotes ("a ""b"", c"), as
// write_sweep_table quotes them. Every later line is a row, kept whatever its number of cells: a
// row whose count differs from the header's is *cut* (the row being written when a run stopped)
// and the readers of figures skip it (`complete`).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shearbox::study {

struct CsvTable {
  std::filesystem::path path;
  std::vector<std::string> header;             // empty for a missing or empty file
  std::vector<std::vector<std::string>> rows;  // every line after the header

  bool complete(const std::vector<std::string>& row) const { return row.size() == header.size(); }
  // The index of a column, or nullopt without it.
  std::optional<std::size_t> column(std::string_view name) const;
  // The index of a column; throws std::runtime_error naming the file and the column without it.
  std::size_t required_column(std::string_view name) const;
};

// Reads `path`; a missing file reads as an empty table (no header, no rows).
CsvTable read_csv(const std::filesystem::path& path);

// A cell as a number (strtod: "nan" and "inf" read as such); NaN for an empty or non-numeric cell.
double csv_number(const std::string& cell);

}  // namespace shearbox::study
