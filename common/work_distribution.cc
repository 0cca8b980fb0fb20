#include "work_distribution.h"

#include <algorithm>
#include <numeric>

namespace pscreep
{
  std::vector<std::vector<unsigned int>>
  longest_first_assignment(const std::vector<double> &costs, unsigned int n_ranks, std::vector<double> initial_load)
  {
    initial_load.resize(std::max(1u, n_ranks), 0.);
    std::vector<unsigned int> order(costs.size());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](unsigned int a, unsigned int b) { return costs[a] > costs[b]; });
    std::vector<std::vector<unsigned int>> jobs(initial_load.size());
    for (const unsigned int j : order)
      {
        const auto least = std::min_element(initial_load.begin(), initial_load.end()) - initial_load.begin();
        jobs[least].push_back(j);
        initial_load[least] += costs[j];
      }
    return jobs;
  }
}  // namespace pscreep
