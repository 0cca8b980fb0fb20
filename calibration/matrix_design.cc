#include "matrix_design.h"

#include "../common/input_error.h"

#include <algorithm>
#include <numeric>

namespace pscreep::calibration
{
  namespace
  {
    // Numbers every pair (factor i level l_i, factor j level l_j), i < j, from 0.
    class PairIndex
    {
    public:
      explicit PairIndex(const std::vector<unsigned int> &n_levels) : n(n_levels)
      {
        for (std::size_t i = 0; i < n.size(); ++i)
          for (std::size_t j = i + 1; j < n.size(); ++j)
            {
              offsets.push_back(count);
              count += std::size_t(n[i]) * n[j];
            }
      }
      std::size_t size() const { return count; }
      /// The pairs a combination holds.
      std::vector<std::size_t> pairs_of(const LevelCombination &c) const
      {
        std::vector<std::size_t> pairs;
        std::size_t k = 0;
        for (std::size_t i = 0; i < n.size(); ++i)
          for (std::size_t j = i + 1; j < n.size(); ++j, ++k)
            pairs.push_back(offsets[k] + std::size_t(c[i]) * n[j] + c[j]);
        return pairs;
      }

    private:
      std::vector<unsigned int> n;
      std::vector<std::size_t> offsets;
      std::size_t count = 0;
    };

    std::size_t product(const std::vector<unsigned int> &n_levels)
    {
      std::size_t p = 1;
      for (unsigned int n : n_levels) p *= n;
      return p;
    }

    std::size_t newly_covered(const std::vector<std::size_t> &pairs, const std::vector<unsigned int> &times_covered)
    {
      return std::count_if(pairs.begin(), pairs.end(), [&](std::size_t p) { return times_covered[p] == 0; });
    }

    // The candidate that covers the most uncovered pairs per unit of cost (ties: the lower
    // cost, then the lower index); none (size()) if no candidate covers a new pair.
    std::size_t best_candidate(const std::vector<std::vector<std::size_t>> &pairs, const std::vector<double> &costs,
                               const std::vector<unsigned int> &times_covered)
    {
      std::size_t best = pairs.size();
      double best_gain = 0.;
      for (std::size_t k = 0; k < pairs.size(); ++k)
        {
          const std::size_t n_new = newly_covered(pairs[k], times_covered);
          if (n_new == 0) continue;
          const double gain = double(n_new) / costs[k];
          if (best == pairs.size() || gain > best_gain || (gain == best_gain && costs[k] < costs[best]))
            best = k, best_gain = gain;
        }
      return best;
    }

    // Drops, the most expensive first, every chosen case whose pairs the others all hold.
    void drop_redundant(std::vector<std::size_t> &chosen, const std::vector<std::vector<std::size_t>> &pairs,
                        const std::vector<double> &costs, std::vector<unsigned int> &times_covered)
    {
      std::vector<std::size_t> by_cost = chosen;
      std::stable_sort(by_cost.begin(), by_cost.end(),
                       [&](std::size_t a, std::size_t b) { return costs[a] > costs[b]; });
      for (const std::size_t k : by_cost)
        {
          const auto &p = pairs[k];
          if (!std::all_of(p.begin(), p.end(), [&](std::size_t q) { return times_covered[q] > 1; })) continue;
          for (std::size_t q : p) --times_covered[q];
          chosen.erase(std::find(chosen.begin(), chosen.end(), k));
        }
    }
  }  // namespace

  std::vector<LevelCombination> full_factorial(const std::vector<unsigned int> &n_levels)
  {
    std::vector<LevelCombination> all;
    if (product(n_levels) == 0) return all;
    LevelCombination c(n_levels.size(), 0);
    while (true)
      {
        all.push_back(c);
        std::size_t i = c.size();
        while (i > 0 && ++c[i - 1] == n_levels[i - 1]) c[--i] = 0;
        if (i == 0) return all;
      }
  }

  std::vector<LevelCombination> pairwise_covering(const std::vector<unsigned int> &n_levels,
                                                  const CombinationCost &cost, const std::string &parameter)
  {
    if (product(n_levels) > max_pairwise_candidates)
      throw InputError("parameter '" + parameter + "' = pairwise: the lists have " + std::to_string(product(n_levels)) +
                       " combinations, more than the " + std::to_string(max_pairwise_candidates) +
                       " the design searches: give fewer levels");
    const std::vector<LevelCombination> candidates = full_factorial(n_levels);
    const PairIndex index(n_levels);
    std::vector<std::vector<std::size_t>> pairs;
    std::vector<double> costs;
    for (const LevelCombination &c : candidates)
      {
        pairs.push_back(index.pairs_of(c));
        costs.push_back(cost(c));
        if (!(costs.back() > 0.)) throw std::logic_error("pairwise_covering: a combination's cost must be > 0");
      }
    std::vector<unsigned int> times_covered(index.size(), 0);
    std::vector<std::size_t> chosen;
    for (std::size_t k; (k = best_candidate(pairs, costs, times_covered)) < candidates.size();)
      {
        chosen.push_back(k);
        for (std::size_t q : pairs[k]) ++times_covered[q];
      }
    drop_redundant(chosen, pairs, costs, times_covered);
    std::sort(chosen.begin(), chosen.end());
    std::vector<LevelCombination> design;
    for (std::size_t k : chosen) design.push_back(candidates[k]);
    return design;
  }

  std::vector<LevelCombination> design_combinations(MatrixDesign design, const std::vector<unsigned int> &n_levels,
                                                    const CombinationCost &cost, const std::string &parameter)
  {
    return design == MatrixDesign::pairwise ? pairwise_covering(n_levels, cost, parameter) : full_factorial(n_levels);
  }

  std::size_t uncovered_pairs(const std::vector<unsigned int> &n_levels, const std::vector<LevelCombination> &design)
  {
    const PairIndex index(n_levels);
    std::vector<bool> covered(index.size(), false);
    for (const LevelCombination &c : design)
      for (std::size_t q : index.pairs_of(c)) covered[q] = true;
    return std::count(covered.begin(), covered.end(), false);
  }
}  // namespace pscreep::calibration
