// Which entries of each sphere's CSR row (DemData::sphere_pair_entries) are in contact, as a bit
// mask a row: the gather visits only those. A settled packing keeps most of its candidates out
// of contact (62 % of the settled pour's entries, 43 % of the dense lattice's), and a candidate
// out of contact holds no record (contact_records.h): its force would be zeros, which add nothing
// (a sum that starts at +0 never becomes -0, so skipping them changes no bit). The mask is the row's own contiguous word, not a scattered read
// of each slot's flag (which cost the dense 2e5 lattice 2.4 %, results/bench/contacts_2026-12-23.md).
#pragma once

#include <atomic>
#include <cstdint>

#include "dem/dem_model.h"

namespace shearbox::dem {

// Rows longer than this have no mask: the gather visits all their entries.
inline constexpr std::int32_t kMaskedRowLength = 64;

inline bool row_is_masked(const DemData& data, std::int32_t sphere) {
  return data.sphere_pair_start[sphere + 1] - data.sphere_pair_start[sphere] <= kMaskedRowLength;
}

// Sets or clears the bit of `entry` (p for side b, ~p for side a) in sphere's row. Atomic: two
// threads' slots may share the row; the order does not matter (or, and-not).
inline void mark_row_entry(DemData& data, std::int32_t sphere, std::int32_t entry, bool touching) {
  if (!row_is_masked(data, sphere)) return;
  const std::int32_t start = data.sphere_pair_start[sphere];
  std::int32_t k = 0;
  while (data.sphere_pair_entries[start + k] != entry) ++k;
  std::atomic_ref<std::uint64_t> mask(data.sphere_pair_touching[sphere]);
  const std::uint64_t bit = std::uint64_t{1} << k;
  if (touching)
    mask.fetch_or(bit, std::memory_order_relaxed);
  else
    mask.fetch_and(~bit, std::memory_order_relaxed);
}

// Pair slot p enters contact (a zeroed record of its block) or leaves it (its record given
// back), and its two rows' bits follow (the force loop, only when the state changes, so a step
// with no change writes no mask). Called by the thread that holds p's block (contact_records.h).
inline void set_pair_touching(DemData& data, std::int32_t p, bool touching, bool friction) {
  if (touching)
    open_pair_record(data, p, friction);
  else
    close_pair_record(data, p);
  mark_row_entry(data, data.pairs[p].a, ~p, touching);
  mark_row_entry(data, data.pairs[p].b, p, touching);
}

// Every row's mask from the slots' records (after a rebuild or a restore set them in bulk); or
// one sphere's (a rebuild's team shares the rows out), its mask already zero.
void mark_touching_rows(DemData& data);
void mark_touching_row(DemData& data, std::int32_t sphere);

}  // namespace shearbox::dem
