// The records of the pair candidates in contact (dem/contact_records.h): a record given back is
// taken again before a new one, the record arrays take memory only for the pages written, and
// through a run on a team of two every contact in force holds one record of its own block, with
// its own contact point, and nothing else holds one.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <set>

#include "dem/contact_geometry.h"
#include "dem/contact_records.h"
#include "dem/dem_engine.h"
#include "dem_test_worlds.h"

namespace shearbox::dem {
namespace {

TEST(ContactRecords, ARecordGivenBackIsTakenAgainBeforeANewOne) {
  ContactRecordBlock block;
  EXPECT_EQ(block.take(), 0);
  EXPECT_EQ(block.take(), 1);
  block.give_back(0);
  EXPECT_EQ(block.take(), 0) << "a record given back must be reused";
  EXPECT_EQ(block.opened, 2) << "reusing must not open a new record";
  EXPECT_EQ(block.take(), 2);
}

// The record arrays are as long as the list; only the pages written may take memory, or the
// records would cost what a slot's outputs did.
TEST(ContactRecords, APagedArrayTakesMemoryOnlyForThePagesWritten) {
  const auto page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  PagedArray<ContactOutput> records(1 << 16);  // 3 MB of address space
  EXPECT_EQ(records.resident_bytes(), 0u);
  const ContactOutput& first = records.construct(0, {Eigen::Vector3d(1.0, 2.0, 3.0), Eigen::Vector3d::Zero()});
  EXPECT_EQ(first.force, Eigen::Vector3d(1.0, 2.0, 3.0));
  EXPECT_EQ(records.resident_bytes(), page);
  records.construct(1 << 15, {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
  EXPECT_EQ(records.resident_bytes(), 2 * page);
  PagedArray<ContactOutput> moved = std::move(records);
  EXPECT_TRUE(records.empty());
  EXPECT_EQ(moved.size(), std::size_t{1} << 16);
  EXPECT_EQ(moved[0].force, Eigen::Vector3d(1.0, 2.0, 3.0));
}

// Square clumps thrown about in a box on a team of two, over several blocks: after every step,
// each block's records are those of its slots in contact (distinct, in range, not closed) and its
// closed ones, nothing more (a record not closed when its contact ends, or opened twice, fails);
// each holds the contact point its slot's geometry gives now (a record wired to another slot
// fails); their count is the engine's count of sphere contacts.
TEST(ContactRecords, EachContactInForceHoldsOneRecordOfItsBlockAndNothingElseDoes) {
  DemEngine engine(testing::clump_lattice_box(8, 3), testing::numerics());
  engine.set_threads(2);
  const DemModel& model = engine.laid_out_model();
  const DemData& d = engine.data();
  testing::ContactChanges changes;
  std::int64_t most_blocks = 0;
  for (int step = 0; step < 1500; ++step) {
    engine.step(1);
    ASSERT_EQ(engine.team_size(), 2) << "the runtime gave fewer threads: the test would test less";
    ASSERT_EQ(d.pair_blocks.size(),
              static_cast<std::size_t>((static_cast<std::int64_t>(d.pairs.size()) + kRecordBlockSlots - 1) /
                                       kRecordBlockSlots));
    most_blocks = std::max<std::int64_t>(most_blocks, static_cast<std::int64_t>(d.pair_blocks.size()));
    std::int64_t records_in_force = 0;
    for (std::size_t b = 0; b < d.pair_blocks.size(); ++b) {
      const ContactRecordBlock& block = d.pair_blocks[b];
      const std::size_t first = b * static_cast<std::size_t>(kRecordBlockSlots);
      const std::size_t end = std::min(d.pairs.size(), first + static_cast<std::size_t>(kRecordBlockSlots));
      ASSERT_LE(static_cast<std::size_t>(block.opened), end - first) << "more records than slots, block " << b;
      std::set<std::int32_t> used(block.closed.begin(), block.closed.end());
      ASSERT_EQ(used.size(), block.closed.size()) << "a record given back twice, block " << b;
      for (std::size_t p = first; p < end; ++p) {
        if (!pair_in_contact(d, static_cast<std::int64_t>(p))) continue;
        const std::int32_t record = d.pair_record[p] - static_cast<std::int32_t>(first);
        ASSERT_GE(record, 0) << "a record of another block, step " << step << ", slot " << p;
        ASSERT_LT(record, block.opened) << "step " << step << ", slot " << p;
        ASSERT_TRUE(used.insert(record).second) << "record " << record << " held twice or given back, step " << step;
        ContactGeometry geometry;
        ASSERT_TRUE(pair_contact_geometry(model, d, d.sphere_position, d.pairs[p].a, d.pairs[p].b, geometry))
            << "a slot holding a record out of contact, step " << step << ", slot " << p;
        ASSERT_EQ(pair_output(d, static_cast<std::int64_t>(p)).point, geometry.point) << "step " << step;
        ++records_in_force;
      }
      ASSERT_EQ(used.size(), static_cast<std::size_t>(block.opened)) << "records neither in force nor given back";
    }
    ASSERT_EQ(d.pair_outputs.size(), d.pairs.size());
    ASSERT_EQ(d.pair_springs.size(), d.pairs.size()) << "a spring a record with friction";
    ASSERT_EQ(records_in_force, engine.contact_statistics().particle_contact_count) << "step " << step;
    changes.observe(d);
  }
  std::printf("[contact records] %lld spheres, up to %lld blocks; %lld contacts made and %lld broken within a list\n",
              static_cast<long long>(engine.sphere_count()), static_cast<long long>(most_blocks),
              static_cast<long long>(changes.made), static_cast<long long>(changes.broken));
  EXPECT_GE(most_blocks, 2) << "one block: the test would not see blocks shared out";
  EXPECT_GT(changes.made, 20) << "contacts must form, or reopening is untested";
  EXPECT_GT(changes.broken, 20) << "contacts must break, or closing is untested";
}

}  // namespace
}  // namespace shearbox::dem
