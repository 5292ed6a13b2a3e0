#include "report/csv_writer.h"

#include <fmt/format.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace shearbox::report {

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns)
    : file_(std::fopen(path.c_str(), "w")), path_(path), columns_(columns.size()) {
  if (!file_) throw std::runtime_error("cannot open " + path + " for writing");
  for (const auto& column : columns) cell(column);
  end_row();
}

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns, std::uintmax_t kept_bytes,
                     std::uint64_t kept_hash)
    : path_(path), columns_(columns.size()), bytes_(kept_bytes) {
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error || size < kept_bytes)
    throw std::runtime_error(fmt::format("cannot continue {}: it has {} bytes, the checkpoint counts {}", path,
                                         error ? 0 : size, kept_bytes));
  // The prefix the checkpoint vouches for must be the one it counted.
  std::FILE* kept = std::fopen(path.c_str(), "rb");
  if (!kept) throw std::runtime_error("cannot open " + path + " for reading");
  std::string block(1 << 16, '\0');
  for (std::uintmax_t left = kept_bytes; left > 0;) {
    const std::size_t n = std::fread(block.data(), 1, static_cast<std::size_t>(std::min<std::uintmax_t>(left, block.size())), kept);
    if (n == 0) break;
    hash_.add(std::string_view(block.data(), n));
    left -= n;
  }
  std::fclose(kept);
  if (hash_.value() != kept_hash)
    throw std::runtime_error(fmt::format("cannot continue {}: its first {} bytes are not those the checkpoint counted "
                                         "(checksum {:016x}, the checkpoint's {:016x}): changed since; pass --force to start afresh",
                                         path, kept_bytes, hash_.value(), kept_hash));
  std::filesystem::resize_file(path, kept_bytes);
  file_ = std::fopen(path.c_str(), "a");
  if (!file_) throw std::runtime_error("cannot open " + path + " for appending");
}

void CsvWriter::sync() {
  if (std::fflush(file_) != 0 || ::fsync(::fileno(file_)) != 0) throw std::runtime_error("cannot sync " + path_);
}

CsvWriter::~CsvWriter() {
  if (file_) std::fclose(file_);
}

CsvWriter& CsvWriter::cell(double value) {
  if (cells_++) row_ += ',';
  row_ += fmt::format("{:.17g}", value);
  return *this;
}

CsvWriter& CsvWriter::cell(std::int64_t value) {
  if (cells_++) row_ += ',';
  row_ += fmt::format("{}", value);
  return *this;
}

CsvWriter& CsvWriter::cell(std::string_view text) {
  if (cells_++) row_ += ',';
  row_ += text;
  return *this;
}

void CsvWriter::end_row() {
  if (cells_ != columns_)
    throw std::logic_error(fmt::format("{}: row of {} cells for {} columns", path_, cells_, columns_));
  row_ += '\n';
  if (std::fwrite(row_.data(), 1, row_.size(), file_) != row_.size() || std::fflush(file_) != 0)
    throw std::runtime_error("cannot write to " + path_);
  bytes_ += row_.size();
  hash_.add(row_);
  row_.clear();
  cells_ = 0;
}

}  // namespace shearbox::report
