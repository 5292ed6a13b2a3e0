// A CSV series written as it is produced: a header, then rows appended and flushed, so a crash
// loses at most the row being written. Numbers are printed with 17 significant digits
// (round-trip exact), so equal files mean equal results.
#pragma once

#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "scene/content_hash.h"

namespace shearbox::report {

class CsvWriter {
 public:
  CsvWriter(const std::string& path, const std::vector<std::string>& columns);
  // Continues the file of an earlier run (a resumed one): keeps its first `kept_bytes` (the
  // header and whole rows) and appends. Throws std::runtime_error if the file is shorter or its
  // first `kept_bytes` do not hash to `kept_hash` (ContentHash::value: changed since).
  CsvWriter(const std::string& path, const std::vector<std::string>& columns, std::uintmax_t kept_bytes,
            std::uint64_t kept_hash);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  // Cells of one row, in column order: numbers or text.
  CsvWriter& cell(double value);
  CsvWriter& cell(std::int64_t value);
  CsvWriter& cell(std::string_view text);
  void end_row();  // writes the row and flushes
  // Makes what was written durable (fsync), before a checkpoint counts it.
  void sync();
  std::uintmax_t bytes() const { return bytes_; }   // the file's length
  std::uint64_t hash() const { return hash_.value(); }  // ContentHash of its bytes

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
  std::string row_;
  std::size_t columns_ = 0;
  std::size_t cells_ = 0;
  std::uintmax_t bytes_ = 0;
  scene::ContentHash hash_;
};

}  // namespace shearbox::report
