// Which combinations of the levels of a case matrix's factors (family, R, N, a0, T, f_r) are
// run: all of them (the full factorial), or a strength-2 covering design (pairwise), in which
// every level of every two factors appears together in at least one case, chosen greedily by
// cost (docs/calibration.md, "The design").
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace pscreep::calibration
{
  enum class MatrixDesign
  {
    full_factorial,  // the Cartesian product of the lists
    pairwise         // every pair of levels of every two factors in at least one case
  };

  /// One case of a design: a level index per factor.
  using LevelCombination = std::vector<unsigned int>;
  /// The expected cost of a combination (> 0).
  using CombinationCost = std::function<double(const LevelCombination &)>;

  /// Every combination of the levels, the last factor varying fastest.
  std::vector<LevelCombination> full_factorial(const std::vector<unsigned int> &n_levels);

  /// A strength-2 covering design, deterministic: from the full factorial, repeatedly the
  /// combination that covers the most uncovered pairs per unit of cost (ties: the lower cost,
  /// then the earlier in full-factorial order), until every pair is covered; then the cases
  /// whose pairs all the others cover are dropped, the most expensive first. Returned in
  /// full-factorial order. Throws InputError (naming `parameter`) for a product of more than
  /// max_pairwise_candidates combinations.
  std::vector<LevelCombination> pairwise_covering(const std::vector<unsigned int> &n_levels,
                                                  const CombinationCost &cost, const std::string &parameter);
  constexpr std::size_t max_pairwise_candidates = 200000;

  /// The design's combinations (full_factorial or pairwise_covering).
  std::vector<LevelCombination> design_combinations(MatrixDesign design, const std::vector<unsigned int> &n_levels,
                                                    const CombinationCost &cost, const std::string &parameter);

  /// The number of pairs of levels of two factors that no combination of `design` holds
  /// (0: every pair is covered).
  std::size_t uncovered_pairs(const std::vector<unsigned int> &n_levels, const std::vector<LevelCombination> &design);
}  // namespace pscreep::calibration
