#include "report/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace shearbox::report {
namespace {

std::runtime_error failure(const std::string& what, const std::string& path) {
  return std::runtime_error("cannot " + what + " " + path + ": " + std::strerror(errno));
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& content) {
  const std::string temporary = path + ".tmp";
  const int file = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (file < 0) throw failure("create", temporary);
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(file, content.data() + written, content.size() - written);
    if (n < 0 && errno == EINTR) continue;  // a signal (SIGINT, SIGTERM) arrived mid-write
    if (n < 0) {
      const std::runtime_error error = failure("write", temporary);
      ::close(file);
      throw error;
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(file) != 0) {
    const std::runtime_error error = failure("sync", temporary);
    ::close(file);
    throw error;
  }
  if (::close(file) != 0) throw failure("close", temporary);
  if (std::rename(temporary.c_str(), path.c_str()) != 0) throw failure("rename " + temporary + " to", path);
  // The rename is durable once the folder's entry is on disk.
  const std::string folder = std::filesystem::path(path).parent_path().empty()
                                 ? std::string(".")
                                 : std::filesystem::path(path).parent_path().string();
  const int directory = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (directory >= 0) {
    ::fsync(directory);
    ::close(directory);
  }
}

void check_writable(const std::string& path, const std::string& option) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw std::invalid_argument(option + " " + path + ": is a folder, not a file");
  const std::string temporary = path + ".tmp";
  const int file = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (file < 0 && errno != EEXIST)
    throw std::invalid_argument(option + " " + path + ": cannot be written (" + temporary + ": " +
                                std::strerror(errno) + ")");
  if (file >= 0) {
    ::close(file);
    ::unlink(temporary.c_str());
  }
}

}  // namespace shearbox::report
