#include "dem/contact_records.h"

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <new>
#include <system_error>

namespace shearbox::dem {

void* map_zero_pages(std::size_t bytes) {
  if (bytes == 0) return nullptr;
  // Private and anonymous: zeros, and no memory until written. MAP_NORESERVE: the list's full
  // length is address space, not a commitment (under strict overcommit the kernel counts it all).
  void* pages = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (pages == MAP_FAILED) throw std::bad_alloc();
  return pages;
}

void unmap_pages(void* pages, std::size_t bytes) {
  if (pages != nullptr) munmap(pages, bytes);
}

namespace {

std::size_t page_size() { return static_cast<std::size_t>(sysconf(_SC_PAGESIZE)); }

// One flag a page of the mapping: resident (written: the records are never read before written).
std::vector<unsigned char> page_residency(const void* pages, std::size_t bytes) {
  std::vector<unsigned char> resident((bytes + page_size() - 1) / page_size());
  if (mincore(const_cast<void*>(pages), bytes, resident.data()) != 0)
    throw std::system_error(errno, std::generic_category(), "mincore of the contact records");
  return resident;
}

}  // namespace

std::size_t resident_bytes(const void* pages, std::size_t bytes) {
  if (pages == nullptr) return 0;
  std::size_t count = 0;
  for (const unsigned char flags : page_residency(pages, bytes)) count += flags & 1u;
  return count * page_size();
}

void copy_written_pages(void* to, const void* from, std::size_t bytes) {
  if (from == nullptr) return;
  const std::vector<unsigned char> resident = page_residency(from, bytes);
  const std::size_t page = page_size();
  for (std::size_t k = 0; k < resident.size(); ++k)
    if (resident[k] & 1u)
      std::memcpy(static_cast<char*>(to) + k * page, static_cast<const char*>(from) + k * page,
                  std::min(page, bytes - k * page));
}

}  // namespace shearbox::dem
