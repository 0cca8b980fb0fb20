// Static distribution of independent jobs over MPI ranks: longest-processing-time first
// (Graham's LPT rule). Jobs are taken in order of decreasing expected cost and each goes to
// the rank with the least cost assigned so far (ties: the lower rank), starting from each
// rank's initial load. Deterministic: every rank computes the same plan without talking to
// the others. With equal costs it is round-robin.
#pragma once

#include <vector>

namespace pscreep
{
  /// For each rank, the indices of its jobs in the order it runs them (decreasing cost; equal
  /// costs in index order). `initial_load` (one per rank, may be empty: zeros) is work a rank
  /// has before the jobs (e.g. a preparation only rank 0 does).
  std::vector<std::vector<unsigned int>> longest_first_assignment(const std::vector<double> &costs,
                                                                  unsigned int n_ranks,
                                                                  std::vector<double> initial_load = {});
}  // namespace pscreep
