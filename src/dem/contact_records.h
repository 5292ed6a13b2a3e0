// What a pair candidate in contact holds: its force and contact point (the gather's inputs) and,
// with friction, its tangential spring. Held only while the candidate touches, as a record of its
// block (kRecordBlockSlots consecutive candidate slots); a candidate out of contact holds a 4-byte
// index, kNoRecord, instead of the 72 bytes of a record. 43 % of the dense lattice's candidates and
// 62 % of the settled pour's are out of contact (touching_rows.h).
//
// A block's records are opened and closed only by the thread whose share of the pair loop holds
// the block (the loop hands out whole blocks, dem_engine.cpp), so they need no lock whatever the
// team; where a record sits changes no arithmetic, so the results stay those of any team.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <vector>

namespace shearbox::dem {

inline constexpr int kRecordBlockShift = 10;
inline constexpr std::int64_t kRecordBlockSlots = std::int64_t{1} << kRecordBlockShift;  // candidates a block
inline constexpr std::int32_t kNoRecord = -1;  // a candidate out of contact

struct ContactOutput {
  Eigen::Vector3d force;  // N, on sphere b (sphere a gets minus this)
  Eigen::Vector3d point;  // m, the contact point, space frame
};

struct ContactRecordBlock {
  std::vector<ContactOutput> output;
  std::vector<Eigen::Vector3d> spring;  // m, xi, in the tangent plane; empty without friction
  std::vector<std::int32_t> closed;     // records of contacts that ended, reopened first

  // Room for `records` records and an eighth more (never beyond one a slot): a rebuild reserves
  // for what it carries, so that contacts forming before the next one seldom grow the block.
  void reserve(std::int64_t records, bool friction) { make_room(records + records / 8 + 4, friction); }

  // A record with zero outputs and spring. A full block grows by a quarter (never beyond one
  // record a slot), not the doubling of push_back: the slack is memory every sphere pays for.
  std::int32_t open(bool friction) {
    if (!closed.empty()) {
      const std::int32_t record = closed.back();
      closed.pop_back();
      output[static_cast<std::size_t>(record)] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
      if (friction) spring[static_cast<std::size_t>(record)].setZero();
      return record;
    }
    const auto held = static_cast<std::int64_t>(output.size());
    if (output.size() == output.capacity()) make_room(held + held / 4 + 4, friction);
    output.push_back({Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
    if (friction) spring.push_back(Eigen::Vector3d::Zero());
    return static_cast<std::int32_t>(output.size() - 1);
  }

  void close(std::int32_t record) { closed.push_back(record); }

 private:
  void make_room(std::int64_t records, bool friction) {
    const auto room = static_cast<std::size_t>(std::min(kRecordBlockSlots, records));
    output.reserve(room);
    if (friction) spring.reserve(room);
  }
};

}  // namespace shearbox::dem
