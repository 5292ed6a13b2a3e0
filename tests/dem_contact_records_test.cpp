// The records of the pair candidates in contact (dem/contact_records.h): a record is opened
// zeroed, a closed one is reopened before the block grows, a block never holds more records than
// slots, and through a run on a team of two every contact in force holds one record of its own
// block, with its own contact point, and nothing else holds one.
#include <gtest/gtest.h>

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

TEST(ContactRecords, AClosedRecordIsReopenedZeroedBeforeTheBlockGrows) {
  ContactRecordBlock block;
  const std::int32_t first = block.open(true);
  const std::int32_t second = block.open(true);
  EXPECT_NE(first, second);
  block.output[static_cast<std::size_t>(first)] = {Eigen::Vector3d(1.0, 2.0, 3.0), Eigen::Vector3d(4.0, 5.0, 6.0)};
  block.spring[static_cast<std::size_t>(first)] = Eigen::Vector3d(7.0, 8.0, 9.0);
  block.close(first);
  const std::size_t held = block.output.size();
  const std::int32_t reopened = block.open(true);
  EXPECT_EQ(reopened, first) << "a closed record must be reused";
  EXPECT_EQ(block.output.size(), held) << "reopening must not grow the block";
  EXPECT_EQ(block.output[static_cast<std::size_t>(reopened)].force, Eigen::Vector3d::Zero());
  EXPECT_EQ(block.output[static_cast<std::size_t>(reopened)].point, Eigen::Vector3d::Zero());
  EXPECT_EQ(block.spring[static_cast<std::size_t>(reopened)], Eigen::Vector3d::Zero());
}

TEST(ContactRecords, ABlockFullOfContactsHoldsOneRecordASlotAndNoSlack) {
  ContactRecordBlock block;
  std::set<std::int32_t> records;
  for (std::int64_t slot = 0; slot < kRecordBlockSlots; ++slot) records.insert(block.open(false));
  EXPECT_EQ(records.size(), static_cast<std::size_t>(kRecordBlockSlots));
  EXPECT_EQ(*records.begin(), 0);
  EXPECT_EQ(*records.rbegin(), kRecordBlockSlots - 1);
  EXPECT_EQ(block.output.capacity(), static_cast<std::size_t>(kRecordBlockSlots)) << "growth beyond a record a slot";
  EXPECT_TRUE(block.spring.empty()) << "a frictionless block holds no springs";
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
  std::int64_t entered = 0;
  std::int64_t left = 0;
  std::int64_t most_blocks = 0;
  std::vector<std::uint8_t> was_touching;
  std::vector<ContactSlot> last_pairs;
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
      std::set<std::int32_t> used(block.closed.begin(), block.closed.end());
      ASSERT_EQ(used.size(), block.closed.size()) << "a record closed twice, block " << b;
      const std::size_t end = std::min(d.pairs.size(), (b + 1) * static_cast<std::size_t>(kRecordBlockSlots));
      for (std::size_t p = b * static_cast<std::size_t>(kRecordBlockSlots); p < end; ++p) {
        if (!pair_in_contact(d, static_cast<std::int64_t>(p))) continue;
        const std::int32_t record = d.pair_record[p];
        ASSERT_GE(record, 0);
        ASSERT_LT(static_cast<std::size_t>(record), block.output.size()) << "step " << step << ", slot " << p;
        ASSERT_TRUE(used.insert(record).second) << "record " << record << " held twice or closed, step " << step;
        ContactGeometry geometry;
        ASSERT_TRUE(pair_contact_geometry(model, d, d.sphere_position, d.pairs[p].a, d.pairs[p].b, geometry))
            << "a slot holding a record out of contact, step " << step << ", slot " << p;
        ASSERT_EQ(pair_output(d, static_cast<std::int64_t>(p)).point, geometry.point) << "step " << step;
        ++records_in_force;
      }
      ASSERT_EQ(used.size(), block.output.size()) << "records neither in force nor closed, block " << b;
      ASSERT_EQ(block.spring.size(), block.output.size()) << "a spring a record with friction";
    }
    ASSERT_EQ(records_in_force, engine.contact_statistics().particle_contact_count) << "step " << step;
    const std::vector<std::uint8_t> touching = testing::pair_slot_states(d).touching;
    if (last_pairs.size() == d.pairs.size() &&
        std::equal(last_pairs.begin(), last_pairs.end(), d.pairs.begin(),
                   [](const ContactSlot& l, const ContactSlot& r) { return l.a == r.a && l.b == r.b; })) {
      for (std::size_t p = 0; p < d.pairs.size(); ++p) {
        entered += !was_touching[p] && touching[p];
        left += was_touching[p] && !touching[p];
      }
    }
    was_touching = touching;
    last_pairs = d.pairs;
  }
  std::printf("[contact records] %lld spheres, up to %lld blocks; %lld contacts made and %lld broken within a list\n",
              static_cast<long long>(engine.sphere_count()), static_cast<long long>(most_blocks),
              static_cast<long long>(entered), static_cast<long long>(left));
  EXPECT_GE(most_blocks, 2) << "one block: the test would not see blocks shared out";
  EXPECT_GT(entered, 20) << "contacts must form, or reopening is untested";
  EXPECT_GT(left, 20) << "contacts must break, or closing is untested";
}

}  // namespace
}  // namespace shearbox::dem
