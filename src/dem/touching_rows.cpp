#include "dem/touching_rows.h"

namespace shearbox::dem {

void mark_touching_row(DemData& data, std::int32_t sphere) {
  if (!row_is_masked(data, sphere)) return;
  const auto s = static_cast<std::size_t>(sphere);
  const std::int32_t start = data.sphere_pair_start[s];
  for (std::int32_t k = 0; start + k < data.sphere_pair_start[s + 1]; ++k) {
    const std::int32_t entry = data.sphere_pair_entries[start + k];
    if (pair_in_contact(data, entry >= 0 ? entry : ~entry)) data.sphere_pair_touching[s] |= std::uint64_t{1} << k;
  }
}

void mark_touching_rows(DemData& data) {
  const std::size_t sphere_count = data.sphere_pair_start.size() - 1;
  data.sphere_pair_touching.assign(sphere_count, 0);
  for (std::size_t s = 0; s < sphere_count; ++s) mark_touching_row(data, static_cast<std::int32_t>(s));
}

}  // namespace shearbox::dem
