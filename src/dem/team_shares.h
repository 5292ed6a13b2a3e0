// How one loop of the step is shared out among the step's team: each thread takes one contiguous
// range, and the ranges' boundaries move so that every thread's range takes the same time.
//
// A static schedule gives each thread the same number of iterations, not the same work. On the
// dense 2e4 lattice on 2 threads (results/bench/team_shares_2026-12-24.md) the first half of the
// pair candidates held 8.7 % more contacts in force than the second, and the second half of the
// bodies gathered 3.4 % of their contacts from records the other thread had just written (the
// pairs across the boundary of the two halves belong to the lower one), a cache line from the
// other core each: each thread waited about 0.15 s of the 2.7 s at one barrier or the other.
// The boundaries follow the threads' measured times (as LAMMPS's `balance ... weight time`
// weighs its partitions), so the shares adapt to whatever makes one range dearer: contacts,
// cross-core reads, or a core the kernel gives to someone else for a while.
//
// Which thread computes an iteration changes no result (every slot and every body is computed
// alike, and the partial sums are order-free), so the shares may follow the clock: the results
// stay bit-identical for any team and any share.
#pragma once

#include <cstdint>
#include <vector>

namespace shearbox::dem {

class TeamShares {
 public:
  // Equal shares for a team of `team` (>= 1) threads, the measured times cleared.
  void reset(int team);
  int team() const { return static_cast<int>(seconds_.size()); }

  // The iterations [begin, end) of `thread`'s share of `count`: the team's ranges tile [0, count)
  // in thread order, each at its fraction of the count.
  struct Range {
    std::int64_t begin;
    std::int64_t end;
  };
  Range range(int thread, std::int64_t count) const;

  // Adds the seconds `thread` spent on its range (each thread its own, no lock).
  void add_time(int thread, double seconds) { seconds_[static_cast<std::size_t>(thread)].seconds += seconds; }

  // By one thread while the others wait: once kStepsPerBalance steps' times are in, each share
  // moves half way to the share its thread's measured rate would finish with the others
  // (w_i' = s_i / sum_j s_j, s_i = w_i / t_i), no share below a quarter of an equal one; the
  // times start again from zero. No allocation (it runs in the step's loop).
  void end_step();

  // Fraction of the whole held by `thread`'s share (tests and reports).
  double share(int thread) const { return boundary_[thread + 1] - boundary_[thread]; }

  // Steps of measured times per move of the boundaries: enough that a move follows the work
  // rather than a clock tick (a step of the 2e4 lattice is about 1 ms a thread).
  static constexpr int kStepsPerBalance = 16;

 private:
  struct alignas(64) ThreadSeconds {  // a cache line each: every thread writes its own each step
    double seconds = 0.0;
  };
  std::vector<double> boundary_ = {0.0, 1.0};  // [team + 1], fractions of the count, rising
  std::vector<double> moved_boundary_ = {0.0, 1.0};  // end_step's new boundaries, [team + 1]
  std::vector<ThreadSeconds> seconds_ = std::vector<ThreadSeconds>(1);
  int steps_measured_ = 0;
};

}  // namespace shearbox::dem
