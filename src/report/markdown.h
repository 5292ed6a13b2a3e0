// Small helpers for the Markdown reports (compare, tradeoff, stress): numbers and table rows.
#pragma once

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

namespace shearbox::report {

// A number with `digits` significant digits; "-" for NaN (a value that does not exist).
inline std::string number_text(double value, int digits = 4) {
  if (std::isnan(value)) return "-";
  return fmt::format("{:.{}g}", value, digits);
}

// A relative value as a percentage with 3 significant digits; "-" for NaN.
inline std::string percent_text(double fraction) {
  if (std::isnan(fraction)) return "-";
  return fmt::format("{:.3g} %", 100.0 * fraction);
}

// "| a | b | c |\n"
inline std::string table_row(const std::vector<std::string>& cells) {
  std::string row = "|";
  for (const std::string& cell : cells) row += " " + cell + " |";
  return row + "\n";
}

// The header and its rule.
inline std::string table_header(const std::vector<std::string>& cells) {
  return table_row(cells) + table_row(std::vector<std::string>(cells.size(), "---"));
}

}  // namespace shearbox::report
