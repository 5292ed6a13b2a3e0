// FNV-1a, 64 bits: a stable hash of bytes, for provenance (scene_hash) and to tell a changed or
// corrupted file (a checkpoint, the CSV prefix it vouches for) from the one written. It guards
// against accidents, not an adversary (it is not cryptographic); hand-written because it is six
// lines and needs no library.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace shearbox::scene {

class ContentHash {
 public:
  ContentHash& add(std::string_view bytes) {
    for (const char c : bytes) {
      value_ ^= static_cast<unsigned char>(c);
      value_ *= kPrime;
    }
    return *this;
  }
  std::uint64_t value() const { return value_; }
  std::string hex() const { return fmt::format("{:016x}", value_); }

 private:
  static constexpr std::uint64_t kOffsetBasis = 14695981039346656037ULL;
  static constexpr std::uint64_t kPrime = 1099511628211ULL;
  std::uint64_t value_ = kOffsetBasis;
};

}  // namespace shearbox::scene
