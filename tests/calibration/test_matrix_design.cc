// The designs of the calibration matrix (calibration/matrix_design.h) and the initial flats
// relative to the Hertz radius: the pairwise design of the quartz matrix the aggregate meets
// covers every pair of levels, is deterministic, needs every one of its cases, keeps the
// expensive levels apart (its dearest case is the cheapest that some pair forces); the full
// factorial is the Cartesian product as before; a0 / a_Hertz gives the Hertz radius of the
// case's family; both flat lists set is an input error. No FEM run.
#include "../../calibration/calibration_parameters.h"
#include "../../calibration/matrix_design.h"
#include "../../calibration/sweep.h"
#include "../../common/input_error.h"
#include "../../common/parameters.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>

using namespace pscreep;
using namespace pscreep::calibration;

namespace
{
  // The matrix the aggregate meets (examples/calibration_quartz.prm).
  const std::vector<std::string> quartz_matrix = {"Calibration/Contact families=grain-grain, grain-wall",
                                                  "Calibration/Grain radii=20e-6, 40e-6, 80e-6",
                                                  "Calibration/Forces=0.05, 0.2, 0.5, 2",
                                                  "Calibration/Initial flat fractions=0, 0.5",
                                                  "Calibration/Temperatures=773, 873, 973",
                                                  "Calibration/Film retardations=1e-3, 1e-2, 0.1, 1"};

  CalibrationParameters parse(std::vector<std::string> overrides)
  {
    std::ofstream("matrix_design_test.prm") << "subsection Calibration\n  set Samples per case = 40\nend\n";
    CalibrationInput in;
    dealii::ParameterHandler prm;
    in.add_parameters(prm);
    read_parameters(prm, "matrix_design_test.prm", overrides);
    return in.settings();
  }

  std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string> &b)
  {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  }

  double hertz(bool wall, double R, double N);

  // The six levels of a case, as numbers (the family as 0 / 1, the flat as a0 / a_Hertz to 1e-9).
  std::vector<double> factors(const CalibrationCase &c)
  {
    const Eq7TrajectoryCase &k = c.conditions;
    const bool wall = k.family == ContactFamily::grain_wall;
    const double fraction = std::round(1e9 * k.initial_flat_radius / hertz(wall, k.grain_radius, k.force)) / 1e9;
    return {wall ? 1. : 0., k.grain_radius, k.force, fraction, k.temperature, k.film_retardation};
  }

  std::vector<std::string> ids(const std::vector<CalibrationCase> &cases)
  {
    std::vector<std::string> v;
    for (const CalibrationCase &c : cases) v.push_back(c.id());
    return v;
  }

  double total_cost(const std::vector<CalibrationCase> &cases)
  {
    double sum = 0.;
    for (const CalibrationCase &c : cases) sum += expected_case_cost(c);
    return sum;
  }

  // The Hertz radius in closed form: a^3 = 3 N r_ij / (4 E*), E* = E_Y / (1 - nu^2) and
  // r_ij = R for two grains, 2 E_Y / (1 - nu^2) and 2 R for a grain on a wall.
  double hertz(bool wall, double R, double N)
  {
    const Material m;
    const double E = (wall ? 2. : 1.) * m.youngs_modulus / (1. - m.poisson_ratio * m.poisson_ratio);
    return std::cbrt(3. * N * (wall ? 2. : 1.) * R / (4. * E));
  }
}  // namespace

TEST(MatrixDesign, PairwiseCoversEveryPairOfTheQuartzMatrix)
{
  const CalibrationParameters full = parse(quartz_matrix);
  const CalibrationParameters pairwise = parse(with(quartz_matrix, {"Calibration/Design=pairwise"}));
  ASSERT_EQ(full.cases.size(), 576u);
  EXPECT_LT(pairwise.cases.size(), 60u);
  // every design case is a case of the full product
  const std::vector<std::string> all = ids(full.cases);
  for (const std::string &id : ids(pairwise.cases)) EXPECT_NE(std::find(all.begin(), all.end(), id), all.end()) << id;
  // every pair of values of every two factors of the full product is in some design case
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < 6; ++i)
    for (std::size_t j = i + 1; j < 6; ++j)
      {
        std::set<std::pair<double, double>> wanted, seen;
        for (const CalibrationCase &c : full.cases) wanted.insert({factors(c)[i], factors(c)[j]});
        for (const CalibrationCase &c : pairwise.cases) seen.insert({factors(c)[i], factors(c)[j]});
        EXPECT_EQ(seen, wanted) << "factors " << i << ", " << j;
        pairs += wanted.size();
      }
  // levels 2, 3, 4, 2, 3, 4: the sum of n_i n_j over i < j is ((sum n)^2 - sum n^2) / 2 = (324 - 58) / 2
  EXPECT_EQ(pairs, 133u);
  // deterministic: the same cases in the same order
  EXPECT_EQ(ids(parse(with(quartz_matrix, {"Calibration/Design=pairwise"})).cases), ids(pairwise.cases));
}

TEST(MatrixDesign, PairwiseKeepsTheExpensiveLevelsApart)
{
  const CalibrationParameters full = parse(quartz_matrix);
  const std::vector<CalibrationCase> design = parse(with(quartz_matrix, {"Calibration/Design=pairwise"})).cases;
  // The dearest case of the full product (grain-wall, 80 um, 0.05 N, slow film, 58 units) is not run.
  const auto dearest = *std::max_element(full.cases.begin(), full.cases.end(), [](const auto &a, const auto &b) {
    return expected_case_cost(a) < expected_case_cost(b);
  });
  EXPECT_NEAR(expected_case_cost(dearest), 2.5 * 2. * std::pow(2., 4. / 3.) * std::pow(0.1, -2. / 3.), 1e-9);
  const std::vector<std::string> run = ids(design);
  EXPECT_EQ(std::count(run.begin(), run.end(), dearest.id()), 0);
  // A design must hold, for every pair, a case with it; so its dearest case costs at least
  // max over pairs of (the cheapest full-product case with that pair): here (80 um, 0.05 N) on
  // a grain pair with a fast film, 2^(4/3) 0.1^(-2/3) = 11.7. The greedy design reaches that bound.
  std::vector<std::vector<double>> levels;
  std::vector<double> costs;
  for (const CalibrationCase &c : full.cases) levels.push_back(factors(c)), costs.push_back(expected_case_cost(c));
  double bound = 0.;
  for (std::size_t i = 0; i < 6; ++i)
    for (std::size_t j = i + 1; j < 6; ++j)
      for (const auto &p : levels)
        {
          double cheapest = std::numeric_limits<double>::infinity();
          for (std::size_t k = 0; k < levels.size(); ++k)
            if (levels[k][i] == p[i] && levels[k][j] == p[j]) cheapest = std::min(cheapest, costs[k]);
          bound = std::max(bound, cheapest);
        }
  EXPECT_NEAR(bound, std::pow(2., 4. / 3.) * std::pow(0.1, -2. / 3.), 1e-9);
  double dearest_run = 0.;
  for (const CalibrationCase &c : design) dearest_run = std::max(dearest_run, expected_case_cost(c));
  EXPECT_NEAR(dearest_run, bound, 1e-9);
  // and the whole design costs under 2 % of the full product (3889 units)
  EXPECT_LT(total_cost(design), 0.02 * total_cost(full.cases));
}

TEST(MatrixDesign, EveryCaseOfThePairwiseDesignIsNeeded)
{
  // On the level indices: the quartz matrix with its cost, and 2^3 and 3^4 with unit cost
  // (their smallest strength-2 arrays have 4 and 9 cases).
  const std::vector<unsigned int> quartz{2, 3, 4, 2, 3, 4};
  const auto unit = [](const LevelCombination &) { return 1.; };
  const std::vector<LevelCombination> binary = pairwise_covering({2, 2, 2}, unit, "Design");
  EXPECT_EQ(binary.size(), 4u);
  const std::vector<LevelCombination> ternary = pairwise_covering({3, 3, 3, 3}, unit, "Design");
  EXPECT_GE(ternary.size(), 9u);
  EXPECT_LE(ternary.size(), 15u);
  const auto dear_last_level = [](const LevelCombination &l) {
    double c = 1.;
    for (unsigned int x : l) c *= 1. + x;
    return c;
  };
  for (const auto &[n, design] : std::vector<std::pair<std::vector<unsigned int>, std::vector<LevelCombination>>>{
         {{2, 2, 2}, binary}, {{3, 3, 3, 3}, ternary}, {quartz, pairwise_covering(quartz, dear_last_level, "Design")}})
    {
      EXPECT_EQ(uncovered_pairs(n, design), 0u);
      for (std::size_t k = 0; k < design.size(); ++k)
        {
          std::vector<LevelCombination> fewer = design;
          fewer.erase(fewer.begin() + k);
          EXPECT_GT(uncovered_pairs(n, fewer), 0u) << "case " << k << " is redundant";
        }
    }
  EXPECT_EQ(uncovered_pairs({2, 2}, {{0, 0}, {1, 1}}), 2u);
  EXPECT_THROW(pairwise_covering({10, 10, 10, 10, 10, 10}, unit, "Design"), InputError);
}

TEST(MatrixDesign, FullFactorialIsTheCartesianProductAsBefore)
{
  EXPECT_EQ(full_factorial({2, 3}), (std::vector<LevelCombination>{{0, 0}, {0, 1}, {0, 2}, {1, 0}, {1, 1}, {1, 2}}));
  const std::vector<std::string> lists = {"Calibration/Contact families=grain-grain, grain-wall",
                                          "Calibration/Grain radii=30e-6, 50e-6",
                                          "Calibration/Forces=0.1, 1.5",
                                          "Calibration/Initial flat radii=0, 1e-6",
                                          "Calibration/Temperatures=823, 873",
                                          "Calibration/Film retardations=1, 1e-3"};
  const auto product = case_matrix({ContactFamily::grain_grain, ContactFamily::grain_wall}, {30e-6, 50e-6}, {0.1, 1.5},
                                   {0., 1e-6}, {823., 873.}, {1., 1e-3});
  EXPECT_EQ(ids(parse(lists).cases), ids(product));
  EXPECT_EQ(ids(parse(with(lists, {"Calibration/Design=full factorial"})).cases), ids(product));
  // the default input: one Hertz case per f_r, as before
  EXPECT_EQ(ids(parse({}).cases),
            (std::vector<std::string>{"gg_R4e-05_N0.5_a00_T873_fr1", "gg_R4e-05_N0.5_a00_T873_fr0.001"}));
}

TEST(MatrixDesign, InitialFlatsRelativeToTheHertzRadius)
{
  const CalibrationParameters s = parse(
    {"Calibration/Contact families=grain-grain, grain-wall", "Calibration/Grain radii=20e-6, 80e-6",
     "Calibration/Forces=0.05, 2", "Calibration/Initial flat fractions=0, 0.5", "Calibration/Film retardations=1"});
  ASSERT_EQ(s.cases.size(), 16u);
  std::set<std::string> distinct;
  for (const CalibrationCase &c : s.cases)
    {
      const Eq7TrajectoryCase &k = c.conditions;
      const double a_H = hertz(k.family == ContactFamily::grain_wall, k.grain_radius, k.force);
      const bool prepared = k.initial_flat_radius > 0.;
      EXPECT_NEAR(k.initial_flat_radius, prepared ? 0.5 * a_H : 0., 1e-12 * a_H) << c.id();
      distinct.insert(c.id());
    }
  EXPECT_EQ(distinct.size(), 16u);  // the case ids (the cache names) tell the flats apart
  EXPECT_EQ(
    std::count_if(s.cases.begin(), s.cases.end(), [](const auto &c) { return c.conditions.initial_flat_radius > 0.; }),
    8);
  // Validation inherits the fractions (a held-out force gets the flats of its own Hertz radius)
  const CalibrationParameters v = parse({"Calibration/Initial flat fractions=0.5", "Validation/Forces=0.2"});
  ASSERT_EQ(v.validation_cases.size(), 2u);
  EXPECT_NEAR(v.validation_cases[0].conditions.initial_flat_radius, 0.5 * hertz(false, 40e-6, 0.2), 1e-18);
  EXPECT_NEAR(v.cases[0].conditions.initial_flat_radius, 0.5 * hertz(false, 40e-6, 0.5), 1e-18);
  // both lists in one section, a negative fraction, a flat beyond the grain: input errors
  // that name the lists
  auto message = [](const std::vector<std::string> &o) -> std::string {
    try
      {
        parse(o);
      }
    catch (const std::exception &e)
      {
        return e.what();
      }
    return "(no error)";
  };
  const std::string both = message({"Calibration/Initial flat radii=0", "Calibration/Initial flat fractions=0.5"});
  EXPECT_NE(both.find("Calibration/Initial flat radii"), std::string::npos) << both;
  EXPECT_NE(both.find("Calibration/Initial flat fractions"), std::string::npos) << both;
  EXPECT_NE(message({"Validation/Initial flat radii=1e-6", "Validation/Initial flat fractions=0.5"})
              .find("Validation/Initial flat fractions"),
            std::string::npos);
  EXPECT_NE(message({"Calibration/Initial flat fractions=-0.5"}).find("Initial flat fractions"), std::string::npos);
  EXPECT_NE(message({"Calibration/Initial flat fractions=50"}).find("Initial flat fractions"), std::string::npos);
}

TEST(MatrixDesign, PairwiseValidationStaysApartFromTheFittedCases)
{
  const std::vector<std::string> design = with(quartz_matrix, {"Calibration/Design=pairwise"});
  const CalibrationParameters s = parse(with(design, {"Validation/Forces=0.3", "Validation/Temperatures=823"}));
  ASSERT_FALSE(s.validation_cases.empty());
  EXPECT_LT(s.validation_cases.size(), 2u * 3u * 2u * 4u);  // fewer than their full product
  for (const CalibrationCase &c : s.validation_cases)
    {
      EXPECT_EQ(c.conditions.force, 0.3);
      EXPECT_EQ(c.conditions.temperature, 823.);
    }
  // a held-out list that names a fitted case is refused, as in the full factorial
  const Eq7TrajectoryCase &k = s.cases.front().conditions;
  auto exactly = [](double x) {
    std::ostringstream t;
    t << std::setprecision(17) << x;
    return t.str();
  };
  EXPECT_THROW(
    parse(with(design, {"Validation/Contact families=" + family_name(k.family),
                        "Validation/Grain radii=" + exactly(k.grain_radius), "Validation/Forces=" + exactly(k.force),
                        "Validation/Initial flat radii=" + exactly(k.initial_flat_radius),
                        "Validation/Temperatures=" + exactly(k.temperature),
                        "Validation/Film retardations=" + exactly(k.film_retardation)})),
    InputError);
}
