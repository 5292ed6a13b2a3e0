// TeamShares (src/dem/team_shares.h): the step's loops shared out by the threads' times.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "dem/team_shares.h"

namespace shearbox::dem {
namespace {

// The ranges of a team tile [0, count) in thread order, with neither gap nor overlap.
void expect_tiling(const TeamShares& shares, std::int64_t count) {
  std::int64_t next = 0;
  for (int t = 0; t < shares.team(); ++t) {
    const TeamShares::Range range = shares.range(t, count);
    EXPECT_EQ(range.begin, next) << "thread " << t << " of " << shares.team() << ", count " << count;
    EXPECT_LE(range.begin, range.end) << "thread " << t;
    next = range.end;
  }
  EXPECT_EQ(next, count);
}

// Runs `balances` rounds in which thread t takes cost[t] seconds a unit of its share a step.
void run_balances(TeamShares& shares, const std::vector<double>& cost, int balances) {
  for (int round = 0; round < balances; ++round)
    for (int step = 0; step < TeamShares::kStepsPerBalance; ++step) {
      for (int t = 0; t < shares.team(); ++t) shares.add_time(t, cost[static_cast<std::size_t>(t)] * shares.share(t));
      shares.end_step();
    }
}

TEST(TeamShares, AFreshTeamSharesEquallyAndItsRangesTileTheLoop) {
  TeamShares shares;
  EXPECT_EQ(shares.team(), 1);
  EXPECT_EQ(shares.range(0, 7).begin, 0);
  EXPECT_EQ(shares.range(0, 7).end, 7);
  for (const int team : {2, 3, 8}) {
    shares.reset(team);
    for (int t = 0; t < team; ++t) EXPECT_DOUBLE_EQ(shares.share(t), 1.0 / team);
    for (const std::int64_t count : {0, 1, 5, 99, 1000}) expect_tiling(shares, count);
  }
}

// A thread that takes twice as long a unit ends with half the other's share (1/3 against 2/3), to
// 1e-3 within 20 balances (the boundary moves half way each time: the error halves), and the
// ranges keep tiling the loop as they move.
TEST(TeamShares, SharesMoveUntilEveryThreadTakesTheSameTime) {
  TeamShares shares;
  shares.reset(2);
  run_balances(shares, {2.0, 1.0}, 20);
  EXPECT_NEAR(shares.share(0), 1.0 / 3.0, 1e-3);
  EXPECT_NEAR(shares.share(1), 2.0 / 3.0, 1e-3);
  for (const std::int64_t count : {3, 100, 12345}) expect_tiling(shares, count);

  shares.reset(3);
  run_balances(shares, {1.0, 2.0, 4.0}, 30);  // rates 1 : 1/2 : 1/4, shares 4/7, 2/7, 1/7
  EXPECT_NEAR(shares.share(0), 4.0 / 7.0, 1e-3);
  EXPECT_NEAR(shares.share(1), 2.0 / 7.0, 1e-3);
  EXPECT_NEAR(shares.share(2), 1.0 / 7.0, 1e-3);
}

// Nothing moves before kStepsPerBalance steps' times are in; a thread with no measured time (a
// loop too short for the clock) moves nothing; no share falls below a quarter of an equal one,
// however slow its thread.
TEST(TeamShares, SharesWaitForTheirStepsIgnoreAnEmptyClockAndKeepAFloor) {
  TeamShares shares;
  shares.reset(2);
  for (int step = 0; step + 1 < TeamShares::kStepsPerBalance; ++step) {
    shares.add_time(0, 3.0);
    shares.add_time(1, 1.0);
    shares.end_step();
  }
  EXPECT_EQ(shares.share(0), 0.5);
  shares.add_time(0, 3.0);
  shares.end_step();
  EXPECT_LT(shares.share(0), 0.5);

  shares.reset(2);
  for (int step = 0; step < TeamShares::kStepsPerBalance; ++step) {
    shares.add_time(0, 1.0);
    shares.end_step();
  }
  EXPECT_EQ(shares.share(0), 0.5) << "thread 1 measured nothing";

  shares.reset(2);
  run_balances(shares, {1000.0, 1.0}, 40);
  EXPECT_NEAR(shares.share(0), 0.125, 1e-9);
  expect_tiling(shares, 1000);
}

}  // namespace
}  // namespace shearbox::dem
