// The longest-first hand-out of jobs over ranks (common/work_distribution.h): hand-computed
// plans, round-robin for equal costs, the initial load of rank 0, and the case where
// round-robin would be 1.5x slower.
#include "../../common/work_distribution.h"

#include <gtest/gtest.h>

#include <algorithm>

using pscreep::longest_first_assignment;

namespace
{
  double makespan(const std::vector<std::vector<unsigned int>> &plan, const std::vector<double> &costs)
  {
    double worst = 0.;
    for (const auto &jobs : plan)
      {
        double sum = 0.;
        for (unsigned int j : jobs) sum += costs[j];
        worst = std::max(worst, sum);
      }
    return worst;
  }
}  // namespace

TEST(WorkDistribution, LongestFirstToTheLeastLoadedRank)
{
  // 5 -> r0; 4 -> r1; 3 -> r1 (4 < 5); 3 -> r0 (5 < 7); 3 -> r1 (7 < 8).
  const auto plan = longest_first_assignment({3, 5, 3, 4, 3}, 2);
  EXPECT_EQ(plan[0], (std::vector<unsigned int>{1, 2}));
  EXPECT_EQ(plan[1], (std::vector<unsigned int>{3, 0, 4}));
}

TEST(WorkDistribution, EqualCostsAreRoundRobin)
{
  const auto plan = longest_first_assignment(std::vector<double>(7, 1.), 3);
  EXPECT_EQ(plan[0], (std::vector<unsigned int>{0, 3, 6}));
  EXPECT_EQ(plan[1], (std::vector<unsigned int>{1, 4}));
  EXPECT_EQ(plan[2], (std::vector<unsigned int>{2, 5}));
  EXPECT_EQ(longest_first_assignment({}, 2).size(), 2u);
  EXPECT_EQ(longest_first_assignment({1., 1.}, 1)[0], (std::vector<unsigned int>{0, 1}));
}

TEST(WorkDistribution, InitialLoadAndTheCaseRoundRobinLoses)
{
  // Rank 0 prepares first (cost 2): the first long job goes to rank 1.
  const auto plan = longest_first_assignment({3, 3, 1}, 2, {2., 0.});
  EXPECT_EQ(plan[0], (std::vector<unsigned int>{1}));
  EXPECT_EQ(plan[1], (std::vector<unsigned int>{0, 2}));
  // One long job and ten short ones: longest first takes 10, round-robin would take 15.
  std::vector<double> costs(11, 1.);
  costs[0] = 10.;
  EXPECT_EQ(makespan(longest_first_assignment(costs, 2), costs), 10.);
}
