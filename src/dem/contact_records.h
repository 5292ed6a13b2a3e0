// What a pair candidate in contact holds: its force and contact point (the gather's inputs) and,
// with friction, its tangential spring. Held only while the candidate touches, as a record of its
// block (kRecordBlockSlots consecutive candidate slots); a candidate out of contact holds a 4-byte
// index, kNoRecord, instead of the 72 bytes of a record. 43 % of the dense lattice's candidates and
// 62 % of the settled pour's are out of contact (touching_rows.h).
//
// Block k's records are elements k * kRecordBlockSlots + r of arrays as long as the list, whose
// memory the kernel provides a page at a time as it is first written (PagedArray): a block opens
// its records from r = 0 up, reopening closed ones first, so only the first pages of each block's
// stretch are ever resident. A record is one index into one array, as a slot's outputs were
// (results/bench/contact_records_2026-12-24.md: records in each block's own growing vector cost
// the gather a pointer load more, and the settled pour 1.5-3 % against these arrays' 1 %).
//
// A block's records are opened and closed only by the thread whose share of the pair loop holds
// the block (the loop hands out whole blocks, dem_engine.cpp), so they need no lock whatever the
// team; where a record sits changes no arithmetic, so the results stay those of any team.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace shearbox::dem {

inline constexpr int kRecordBlockShift = 10;
inline constexpr std::int64_t kRecordBlockSlots = std::int64_t{1} << kRecordBlockShift;  // candidates a block
inline constexpr std::int32_t kNoRecord = -1;  // a candidate out of contact

struct ContactOutput {
  Eigen::Vector3d force;  // N, on sphere b (sphere a gets minus this)
  Eigen::Vector3d point;  // m, the contact point, space frame
};

// Which of a block's records are in use: those below `opened` but the closed ones.
struct ContactRecordBlock {
  std::int32_t opened = 0;
  std::vector<std::int32_t> closed;  // reopened first, so the records in use stay packed low

  // A record's index in the block, r (its element is k * kRecordBlockSlots + r).
  std::int32_t take() {
    if (closed.empty()) return opened++;
    const std::int32_t record = closed.back();
    closed.pop_back();
    return record;
  }
  void give_back(std::int32_t record) { closed.push_back(record); }
};

// Pages of zeros mapped for `bytes` (none for 0); throws std::bad_alloc when the kernel refuses.
// Hand-written over mmap rather than a library container: std::vector writes every element, and a
// page written once is resident for good, which is the memory this file saves.
void* map_zero_pages(std::size_t bytes);
void unmap_pages(void* pages, std::size_t bytes);
std::size_t resident_bytes(const void* pages, std::size_t bytes);  // of those written so far
// The pages of `from` written so far copied to the same places of `to` (zero pages, as long).
void copy_written_pages(void* to, const void* from, std::size_t bytes);

// `count` elements of T, each to be made (construct) before it is read; a page of them takes
// memory only once one of its elements is written.
template <class T>
class PagedArray {
  static_assert(std::is_trivially_destructible_v<T>, "the pages are unmapped without destroying their elements");
  static_assert(std::is_standard_layout_v<T> && sizeof(T) % sizeof(double) == 0, "elements of plain doubles");

 public:
  PagedArray() = default;
  explicit PagedArray(std::size_t count)
      : values_(static_cast<T*>(map_zero_pages(count * sizeof(T)))), count_(count) {}
  PagedArray(PagedArray&& other) noexcept
      : values_(std::exchange(other.values_, nullptr)), count_(std::exchange(other.count_, 0)) {}
  PagedArray& operator=(PagedArray&& other) noexcept {
    if (this != &other) {
      unmap_pages(values_, count_ * sizeof(T));
      values_ = std::exchange(other.values_, nullptr);
      count_ = std::exchange(other.count_, 0);
    }
    return *this;
  }
  // A copy writes only the pages the original wrote. Byte for byte: the elements are plain
  // doubles (Eigen's fixed vectors copy their storage; std::is_trivially_copyable says no only
  // because their copy constructor is user-provided).
  PagedArray(const PagedArray& other) : PagedArray(other.count_) {
    copy_written_pages(values_, other.values_, count_ * sizeof(T));
  }
  PagedArray& operator=(const PagedArray& other) {
    if (this != &other) *this = PagedArray(other);
    return *this;
  }
  ~PagedArray() { unmap_pages(values_, count_ * sizeof(T)); }

  T& construct(std::size_t i, const T& value) { return *std::construct_at(values_ + i, value); }
  T& operator[](std::size_t i) { return values_[i]; }
  const T& operator[](std::size_t i) const { return values_[i]; }
  std::size_t size() const { return count_; }
  bool empty() const { return count_ == 0; }
  std::size_t resident_bytes() const { return dem::resident_bytes(values_, count_ * sizeof(T)); }

 private:
  T* values_ = nullptr;
  std::size_t count_ = 0;
};

}  // namespace shearbox::dem
