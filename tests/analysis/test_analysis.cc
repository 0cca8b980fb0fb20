// The constitutive analysis (`pscreep analyze`) on synthetic creep runs with known xi, n, H,
// m and q: each is recovered to 1e-3 or within its stated fit uncertainty; bad input gives
// one-line errors or entries marked not available.
#include "synthetic_creep_runs.h"

#include "../../analysis/analysis_tables.h"
#include "../../analysis/paper_results.h"
#include "../../analysis/study_analysis.h"
#include "../../common/input_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

namespace fs = std::filesystem;
using namespace pscreep;
using namespace pscreep::analysis;

namespace
{
  // eps = c s^x1 (1 + s)^(x2 - x1): local exponent x1 for s << 1, x2 for s >> 1.
  std::function<double(double)> crossover(double c, double x1, double x2)
  {
    return [=](double s) { return c * std::pow(s, x1) * std::pow(1. + s, x2 - x1); };
  }

  fs::path fresh(const std::string &name)
  {
    fs::remove_all(name);
    fs::create_directories(name);
    return name;
  }

  StudyAnalysisParameters default_settings() { return {}; }
}  // namespace

TEST(SmoothCreepCurve, PowerLawRateIsExact)
{
  synthetic::Run r;
  synthetic::sample(
    r, [](double s) { return 0.01 * std::pow(s, 0.4); }, 1., 1e-4, 0.14, 8);  // chain-like density
  const SmoothCreepCurve c(r.time, r.strain, {}, SmoothingParameters{});
  for (double t : {1e-3, 1., 300.})
    {
      const double exact = 0.4 * 0.01 * std::pow(t, -0.6);
      EXPECT_NEAR(c.strain_rate(t) / exact, 1., 1e-9) << t;
      EXPECT_NEAR(c.log_slope(t), 0.4, 1e-9);
    }
}

TEST(SmoothCreepCurve, RunStoppedAtAStrainLevelReachesIt)
{
  // Real runs stop at the stop strain to rounding (0.1399999999999998 for 0.14).
  synthetic::Run r;
  synthetic::sample(
    r, [](double s) { return 0.01 * std::pow(s, 0.4); }, 1., 1e-4, 0.1);
  r.time.push_back(std::pow(14., 2.5));
  r.strain.push_back(0.1399999999999998);
  const SmoothCreepCurve c(r.time, r.strain, {}, SmoothingParameters{});
  EXPECT_NEAR(c.time_at_strain(0.14), std::pow(14., 2.5), 1e-6);
  EXPECT_LT(c.time_at_strain(0.1401), 0.);
}

TEST(SmoothCreepCurve, NoisyCurveRateWithinOnePercent)
{
  // 1e-4 relative noise on a non-power-law curve: finite differences of 20 states per decade
  // would err by ~1e-4 / (0.05 ln 10 * 0.5) ~ 0.2 %, locally; the smoothing keeps the rate
  // within 1 % everywhere and within 0.2 % on average.
  synthetic::Run r;
  const auto f = crossover(1e-2, 0.7, 0.3);
  synthetic::sample(r, f, 1., 1e-3, 0.14, 20);
  unsigned int seed = 12345;
  for (double &e : r.strain)
    {
      seed = seed * 1103515245u + 12345u;
      e *= 1. + 1e-4 * ((seed >> 8) % 2001 / 1000. - 1.);
    }
  const SmoothCreepCurve c(r.time, r.strain, {}, SmoothingParameters{});
  double mean_error = 0.;
  int n = 0;
  for (double t = 1e-2; t < 0.5 * r.time.back(); t *= 1.5, ++n)
    {
      const double h = 1e-6 * t;
      const double exact = (f(t + h) - f(t - h)) / (2 * h);
      const double err = std::abs(c.strain_rate(t) / exact - 1.);
      EXPECT_LT(err, 1e-2) << t;
      mean_error += err;
    }
  EXPECT_LT(mean_error / n, 2e-3);
}

TEST(CreepExponents, PowerLawGivesXiAndTheConsistencyChecks)
{
  const fs::path d = fresh("analysis_power_law");
  synthetic::Run r;
  synthetic::sample(
    r, [](double s) { return 0.01 * std::pow(s, 0.4); }, 1., 1e-4, 0.14);
  synthetic::write_run(d / "run", r);
  const StudyAnalysis a(d.string(), "", default_settings());
  ASSERT_EQ(a.runs().size(), 1u);
  for (const WindowExponents *w : {&a.exponents()[0].early, &a.exponents()[0].late})
    {
      ASSERT_TRUE(w->xi.available && w->a.available && w->b.available);
      EXPECT_NEAR(w->xi.value, 0.4, 1e-6);
      EXPECT_NEAR(w->a.value, 0.6, 1e-6);
      EXPECT_NEAR(w->b.value, 1.5, 1e-6);
      EXPECT_LT(w->xi.uncertainty, 1e-6);
      EXPECT_NEAR(w->a_check, 0., 1e-6);
      EXPECT_NEAR(w->b_check, 0., 1e-6);
    }
  // Early window from eps = 0.1 % to 1 %: t = (0.1)^2.5 to 1 s.
  EXPECT_NEAR(a.exponents()[0].early.xi.time_begin, std::pow(0.1, 2.5), 1e-9);
  EXPECT_NEAR(a.exponents()[0].early.xi.time_end, 1., 1e-9);
}

namespace
{
  /// One run crossing over from t^0.7 to t^0.3 at t = 1 s, with an early window at 1e-6 to
  /// 1e-5 strain (2.5 decades before the crossover).
  StudyAnalysis crossover_analysis(const std::string &name, ExponentWindowParameters::LateWindow late)
  {
    const fs::path d = fresh(name);
    synthetic::Run r;
    synthetic::sample(r, crossover(1e-3, 0.7, 0.3), 1., 1e-6, 0.14);
    synthetic::write_run(d / "run", r);
    StudyAnalysisParameters s;
    s.windows.early_strain_begin = 1e-6;
    s.windows.early_strain_end = 1e-5;
    s.windows.late_window = late;
    return StudyAnalysis(d.string(), "", s);
  }
}  // namespace

TEST(CreepExponents, EarlyAndLateExponentsOfACrossover)
{
  // x1 = 0.7 early, x2 = 0.3 late; the windows are set so that the crossover (s = 1) is
  // > 2.5 decades from both: the fits recover x1 and x2 to 1e-3 and within their uncertainty.
  const StudyAnalysis a = crossover_analysis("analysis_crossover", ExponentWindowParameters::LateWindow::last_decades);
  const CreepExponents &e = a.exponents()[0];
  std::cout << "MEASURED xi early " << e.early.xi.value << " +- " << e.early.xi.uncertainty << " (truth 0.7), late "
            << e.late.xi.value << " +- " << e.late.xi.uncertainty << " (truth 0.3); a late " << e.late.a.value
            << ", b late " << e.late.b.value << "\n";
  EXPECT_NEAR(e.early.xi.value, 0.7, 1e-3);
  EXPECT_NEAR(e.late.xi.value, 0.3, 1e-3);
  EXPECT_LE(std::abs(e.early.xi.value - 0.7), 2 * e.early.xi.uncertainty + 1e-9);
  EXPECT_LE(std::abs(e.late.xi.value - 0.3), 2 * e.late.xi.uncertainty + 1e-9);
  // a = 1 - xi and b = (1 - xi)/xi hold asymptotically.
  EXPECT_NEAR(e.late.a.value, 0.7, 2e-3);
  EXPECT_NEAR(e.late.b.value, 0.7 / 0.3, 1e-2);
  EXPECT_LT(std::abs(e.late.a_check), 2e-3);
}

TEST(CreepExponents, LateWindowAfterTheCrossover)
{
  // The same run: the early (0.7) and late (0.3) power laws are 1e-3 s^0.7 and 1e-3 s^0.3
  // asymptotically, so they meet at t_x = 1 s (k = 1). The after-crossover window starts at
  // 3 t_x and runs to the end: 6.7 decades, in which the local exponent falls from 0.4 to 0.3.
  const StudyAnalysis a =
    crossover_analysis("analysis_after_crossover", ExponentWindowParameters::LateWindow::after_crossover);
  const CreepExponents &e = a.exponents()[0];
  std::cout << "MEASURED t_x " << e.crossover_time << " s, late window " << e.late.xi.time_begin << "-"
            << e.late.xi.time_end << " s, xi " << e.late.xi.value << "\n";
  EXPECT_NEAR(e.crossover_time, 1., 0.02);
  ASSERT_TRUE(e.late.xi.available);
  EXPECT_DOUBLE_EQ(e.late.xi.time_begin, 3. * e.crossover_time);
  EXPECT_GT(e.late.xi.value, 0.3);
  EXPECT_LT(e.late.xi.value, 0.35);
  EXPECT_TRUE(a.to_json()["runs"][0]["exponents"].contains("crossover_time_s"));
}

namespace
{
  /// The paper's matrix: T = 773, 873, 973 K at 80 MPa; p = 40, 80, 120 MPa at 873 K;
  /// r = 20, 40, 80 um at 873 K, 80 MPa (7 runs, the reference run shared).
  struct Conditions
  {
    double T, p, r;
  };

  /// The runs of `cs` (run_0, run_1, ... in that order) with the truth's rates.
  fs::path write_runs(const std::string &name, const synthetic::Truth &truth, const std::string &geometry, double fr,
                      const std::vector<Conditions> &cs, const std::function<double(double)> &shape)
  {
    const fs::path d = fresh(name);
    int i = 0;
    for (const Conditions &c : cs)
      {
        synthetic::Run r;
        r.geometry = geometry;
        r.T = c.T, r.p = c.p, r.r = c.r, r.fr = fr;
        // The same start time for every run: the sampling is not aligned with k t.
        synthetic::sample(r, shape, truth.rate_constant(c.p, c.T, c.r), 1e-2, 0.15);
        synthetic::write_run(d / ("run_" + std::to_string(i++)), r);
      }
    return d;
  }

  fs::path write_matrix(const std::string &name, const synthetic::Truth &truth, const std::string &geometry, double fr,
                        bool with_pressures = true,
                        const std::function<double(double)> &shape = crossover(2e-3, 0.6, 0.25))
  {
    std::vector<Conditions> cs = {
      {773, 80e6, 40e-6}, {873, 80e6, 40e-6}, {973, 80e6, 40e-6}, {873, 80e6, 20e-6}, {873, 80e6, 80e-6}};
    if (with_pressures) cs.insert(cs.end(), {{873, 40e6, 40e-6}, {873, 120e6, 40e-6}});
    return write_runs(name, truth, geometry, fr, cs, shape);
  }

  const ApparentFamily &family(const StudyAnalysis &a, ApparentQuantity q)
  {
    for (const auto &f : a.families())
      if (f.quantity == q) return f;
    throw std::runtime_error("no family " + symbol(q));
  }
}  // namespace

TEST(ApparentParameters, RecoversNHAndMAtEveryStrainLevel)
{
  const synthetic::Truth truth;
  const fs::path d = write_matrix("analysis_matrix", truth, "3d", 1.);
  const StudyAnalysis a(d.string(), "", default_settings());
  ASSERT_EQ(a.runs().size(), 7u);
  ASSERT_EQ(a.families().size(), 3u);  // one family per quantity
  const struct
  {
    ApparentQuantity q;
    double truth;
  } cases[] = {{ApparentQuantity::stress_exponent, truth.n},
               {ApparentQuantity::activation_enthalpy, truth.H / 1e3},
               {ApparentQuantity::grain_size_exponent, truth.m}};
  for (const auto &c : cases)
    {
      const ApparentFamily &f = family(a, c.q);
      EXPECT_EQ(f.members.size(), 3u);
      ASSERT_EQ(f.values.size(), 6u);
      for (const auto &v : f.values)
        {
          ASSERT_TRUE(v.available) << symbol(c.q) << " at " << v.strain << ": " << v.note;
          EXPECT_NEAR(v.value / c.truth, 1., 1e-3) << symbol(c.q) << " at strain " << v.strain;
          std::cout << "MEASURED " << symbol(c.q) << "(" << v.strain << ") = " << v.value << " +- " << v.uncertainty
                    << " (truth " << c.truth << ")\n";
          EXPECT_GE(v.uncertainty, 0.);
          EXPECT_LT(v.uncertainty, 1e-3 * c.truth);
        }
    }
  // Table 2: one record, H_0/n_0 at 0.5 %, H_inf/n_inf at 14 %, xi_late of the reference run.
  ASSERT_EQ(a.table2().size(), 1u);
  const Table2Record &t = a.table2()[0];
  EXPECT_EQ(t.geometry, "3d");
  EXPECT_NEAR(t.H0, 150., 0.15);
  EXPECT_NEAR(t.H_inf, 150., 0.15);
  EXPECT_NEAR(t.n0, 1.7, 1.7e-3);
  EXPECT_NEAR(t.n_inf, 1.7, 1.7e-3);
  EXPECT_DOUBLE_EQ(t.H0_strain, 0.005);
  EXPECT_DOUBLE_EQ(t.H_inf_strain, 0.14);
  EXPECT_EQ(t.reference_run, "run_1");  // 873 K, 80 MPa, 40 um: in the T and the p series
  EXPECT_TRUE(std::isfinite(t.xi_late));
  const nlohmann::json j = a.to_json()["table2"][0];
  for (const char *k : {"geometry", "film_retardation", "xi_late", "xi_late_uncertainty", "H0_kJ_per_mol",
                        "H_inf_kJ_per_mol", "n0", "n_inf"})
    EXPECT_TRUE(j.contains(k)) << k;
}

TEST(Table2, WithoutTemperaturesTheReferenceRunIsInTheNAndTheMFamily)
{
  // One temperature (as the 1e4-sphere study): pressures at 40 um, radii at 80 MPa. The
  // reference run is 80 MPa, 40 um (run_4, in both families), not the first run of the group.
  const synthetic::Truth truth;
  const fs::path d =
    write_runs("analysis_one_temperature", truth, "3d", 1.,
               {{873, 40e6, 40e-6}, {873, 120e6, 40e-6}, {873, 80e6, 20e-6}, {873, 80e6, 80e-6}, {873, 80e6, 40e-6}},
               crossover(2e-3, 0.6, 0.25));
  const StudyAnalysis a(d.string(), "", default_settings());
  ASSERT_EQ(a.table2().size(), 1u);
  EXPECT_EQ(a.table2()[0].reference_run, "run_4");
  EXPECT_EQ(a.table2_paper()[0].reference_run, "run_4");
  EXPECT_FALSE(std::isfinite(a.table2()[0].H0));  // no temperature family
  EXPECT_TRUE(std::isfinite(a.table2()[0].n0));
}

TEST(Table2Paper, LatePrefactorGivesXiTimesNAndH)
{
  // eps = c (k t)^xi with k ~ p^n exp(-H/RT): the late power law eps = A t^xi has
  // A = c k^xi, so the paper's n_inf and H_inf are xi n and xi H; n_0 and H_0 are the
  // fixed-strain n and H (exact at every strain for runs of one shape).
  const synthetic::Truth truth;
  const double xi = 0.4;
  const fs::path d =
    write_matrix("analysis_paper", truth, "3d", 1., true, [xi](double s) { return 2e-3 * std::pow(s, xi); });
  const StudyAnalysis a(d.string(), "", default_settings());
  ASSERT_EQ(a.table2_paper().size(), 1u);
  const Table2Record &t = a.table2_paper()[0];
  std::cout << "MEASURED table2_paper: " << t.to_json().dump() << "\n";
  EXPECT_EQ(t.geometry, "3d");
  EXPECT_NEAR(t.n_inf, xi * truth.n, 1e-6);
  EXPECT_NEAR(t.H_inf, xi * truth.H / 1e3, 1e-4);
  EXPECT_NEAR(t.n0, truth.n, 1e-3 * truth.n);
  EXPECT_NEAR(t.H0, truth.H / 1e3, 1e-3 * truth.H / 1e3);
  EXPECT_DOUBLE_EQ(t.n0_strain, 2e-3);
  EXPECT_NEAR(t.xi_late, xi, 1e-6);
  EXPECT_EQ(t.reference_run, "run_1");
  // Three runs per family: the uncertainty is defined and tiny for an exact power law.
  EXPECT_GE(t.n_inf_uncertainty, 0.);
  EXPECT_LT(t.n_inf_uncertainty, 1e-6);
  EXPECT_NEAR(t.details["n_inf"]["shared_late_xi"].get<double>(), xi, 1e-6);
  EXPECT_LT(t.details["n_inf"]["nonparallel"].get<double>(), 1e-9);  // parallel curves
  EXPECT_EQ(t.details["H_inf"]["runs"].get<std::size_t>(), 3u);
  // The fixed-strain table of the same runs keeps n and H (they differ by the factor xi).
  EXPECT_NEAR(a.table2()[0].n_inf, truth.n, 1e-3 * truth.n);
  const nlohmann::json j = a.to_json()["table2_paper"][0];
  for (const char *k : {"geometry", "film_retardation", "xi_late", "xi_late_uncertainty", "H0_kJ_per_mol",
                        "H_inf_kJ_per_mol", "n0", "n_inf", "n_inf_uncertainty", "late_prefactor_fits"})
    EXPECT_TRUE(j.contains(k)) << k;
}

TEST(Table2Paper, SharedLateXiMakesTheSlopesIndependentOfTheTimeUnit)
{
  // Late exponents that differ from run to run (0.36 to 0.44, eps = c (k t)^xi_j): with one xi
  // per run, ln A_j = ln eps - xi_j ln t would shift by xi_j ln(unit) and the slopes would
  // depend on the time unit. With the family's shared xi they must not: every run 1000 times
  // faster (the time unit changed by 1000) gives the same n_inf and H_inf.
  const auto write = [](const std::string &name, double speed) {
    const fs::path d = fresh(name);
    const synthetic::Truth truth;
    struct C
    {
      double T, p, xi;
    };
    const C cs[] = {{773, 80e6, 0.36}, {873, 80e6, 0.40}, {973, 80e6, 0.44}, {873, 40e6, 0.42}, {873, 120e6, 0.38}};
    int i = 0;
    for (const C &c : cs)
      {
        synthetic::Run r;
        r.T = c.T, r.p = c.p;
        synthetic::sample(
          r, [xi = c.xi](double s) { return 2e-3 * std::pow(s, xi); }, speed * truth.rate_constant(c.p, c.T, r.r), 1e-2,
          0.15);
        synthetic::write_run(d / ("run_" + std::to_string(i++)), r);
      }
    return d.string();
  };
  const StudyAnalysis a(write("analysis_paper_slow", 1.), "", default_settings());
  const StudyAnalysis b(write("analysis_paper_fast", 1e3), "", default_settings());
  const Table2Record &ta = a.table2_paper()[0], &tb = b.table2_paper()[0];
  std::cout << "MEASURED unequal late xi, table2_paper: " << ta.to_json().dump() << "\n";
  ASSERT_TRUE(std::isfinite(ta.n_inf) && std::isfinite(ta.H_inf));
  EXPECT_NEAR(tb.n_inf / ta.n_inf, 1., 1e-6);
  EXPECT_NEAR(tb.H_inf / ta.H_inf, 1., 1e-6);
  // The shared xi is the mean of the members' exponents (their late windows are equally long).
  EXPECT_NEAR(ta.details["H_inf"]["shared_late_xi"].get<double>(), 0.40, 1e-6);
  EXPECT_NEAR(ta.details["n_inf"]["shared_late_xi"].get<double>(), 0.40, 1e-6);
  // The curves are not parallel: the uncertainty says by how much that moves the slopes.
  // (H: 0.67 kJ/mol for xi from 0.36 to 0.44; the exact power laws leave no other error).
  EXPECT_GT(ta.details["H_inf"]["nonparallel"].get<double>(), 0.1);
  EXPECT_GE(ta.H_inf_uncertainty, ta.details["H_inf"]["nonparallel"].get<double>());
}

TEST(ApparentParameters, OnePressureOnlyMarksNNotAvailable)
{
  const synthetic::Truth truth;
  const fs::path d = write_matrix("analysis_one_pressure", truth, "1d_isostatic", 1e-3, false);
  const StudyAnalysis a(d.string(), "", default_settings());
  ASSERT_EQ(a.table2().size(), 1u);
  const Table2Record &t = a.table2()[0];
  EXPECT_EQ(t.geometry, "1d_isostatic");
  EXPECT_DOUBLE_EQ(t.film_retardation, 1e-3);
  EXPECT_FALSE(std::isfinite(t.n0));
  EXPECT_FALSE(std::isfinite(t.n_inf));
  EXPECT_NEAR(t.H0, 150., 0.15);
  ASSERT_FALSE(t.notes.empty());
  EXPECT_NE(t.notes[0].find("n not available"), std::string::npos);
  const nlohmann::json j = a.to_json()["table2"][0];
  EXPECT_TRUE(j["n0"].is_null());
  EXPECT_TRUE(j["n_inf"].is_null());
}

TEST(ClassicLaw, Equation9RunIsFittedExactlyAndAPowerLawIsNot)
{
  // phi(t) = -(1/q) ln(K q t + exp(-q phi0)) (eq. 10), eps = (phi0 - phi)/3: eq. 9 holds exactly.
  const double q = 20., phi0 = 0.4, K = 1e-4;
  const fs::path d = fresh("analysis_classic");
  synthetic::Run r;
  synthetic::sample(
    r, [&](double t) { return (phi0 + std::log(K * q * t + std::exp(-q * phi0)) / q) / 3.; }, 1., 1e-2, 0.12);
  for (double e : r.strain) r.porosity.push_back(phi0 - 3. * e);
  synthetic::write_run(d / "eq9", r);
  synthetic::Run p;
  synthetic::sample(
    p, [](double s) { return 0.01 * std::pow(s, 0.4); }, 1., 1e-4, 0.12);
  for (double e : p.strain) p.porosity.push_back(phi0 - 3. * e);
  synthetic::write_run(d / "power_law", p);
  const StudyAnalysis a(d.string(), "", default_settings());
  ASSERT_EQ(a.runs().size(), 2u);
  ASSERT_EQ(a.runs()[0].run.name, "eq9");
  const ClassicLawTest &e = a.classic_law()[0], &w = a.classic_law()[1];
  ASSERT_TRUE(e.log_rate_vs_porosity.available && e.inverse_rate_vs_time.available);
  EXPECT_NEAR(e.log_rate_vs_porosity.slope / q, 1., 1e-3);
  EXPECT_GT(e.log_rate_vs_porosity.r_squared, 1. - 1e-6);
  EXPECT_NEAR(e.inverse_rate_vs_time.slope / (3 * q), 1., 1e-3);
  EXPECT_GT(e.inverse_rate_vs_time.r_squared, 1. - 1e-5);  // smoothing error of the log curve ~1e-6
  std::cout << "MEASURED eq9 run: q = " << e.log_rate_vs_porosity.slope << " (truth " << q << "), R^2 "
            << e.log_rate_vs_porosity.r_squared << "; 1/rate slope " << e.inverse_rate_vs_time.slope << " (truth "
            << 3 * q << "), R^2 " << e.inverse_rate_vs_time.r_squared << "\nMEASURED power-law run: eq. 9 R^2 "
            << w.log_rate_vs_porosity.r_squared << ", rms " << w.log_rate_vs_porosity.rms_residual << "; 1/rate R^2 "
            << w.inverse_rate_vs_time.r_squared << ", rms relative " << w.inverse_rate_vs_time.rms_residual << "\n";
  // The power law eps ~ t^0.4 follows neither line.
  EXPECT_LT(w.log_rate_vs_porosity.r_squared, 0.99);
  EXPECT_GT(w.inverse_rate_vs_time.rms_residual, 1e-2);
}

TEST(AnalysisInput, DirectoryWithoutRunsIsAnInputError)
{
  const fs::path d = fresh("analysis_empty");
  fs::create_directories(d / "not_a_run");
  try
    {
      StudyAnalysis a(d.string(), "", default_settings());
      FAIL() << "no error";
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("no creep runs"), std::string::npos) << e.what();
    }
}

// A damaged run (results.h5 not HDF5, or without its strain series) stops the analysis,
// naming it; with skip_damaged (--skip-damaged) it is skipped and listed with its reason.
TEST(AnalysisInput, DamagedRunsStopTheAnalysisOrAreSkippedWhenAsked)
{
  const fs::path d = fresh("analysis_missing_dataset");
  synthetic::Run r;
  synthetic::sample(
    r, [](double s) { return 0.01 * std::pow(s, 0.4); }, 1., 1e-4, 0.14);
  synthetic::write_run(d / "good", r);
  synthetic::write_run(d / "no_strain", r, false);
  fs::create_directories(d / "garbage");
  synthetic::write_text(d / "garbage" / "summary.json", synthetic::summary_text(r));
  synthetic::write_text(d / "garbage" / "results.h5", "not HDF5");
  try
    {
      const StudyAnalysis a(d.string(), "", default_settings());
      FAIL() << "a damaged run was analysed";
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("garbage"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("--skip-damaged"), std::string::npos) << e.what();
    }
  StudyAnalysisParameters skip = default_settings();
  skip.skip_damaged = true;
  const StudyAnalysis a(d.string(), "", skip);
  ASSERT_EQ(a.runs().size(), 1u);
  ASSERT_EQ(a.skipped().size(), 2u);
  ASSERT_EQ(a.damaged().size(), 2u);
  EXPECT_EQ(a.damaged()[0].first, "garbage");
  EXPECT_NE(a.damaged()[0].second.find("results.h5 cannot be read"), std::string::npos) << a.damaged()[0].second;
  EXPECT_EQ(a.damaged()[1].first, "no_strain");
  EXPECT_NE(a.damaged()[1].second.find("/time_series/strain"), std::string::npos) << a.damaged()[1].second;
  EXPECT_EQ(a.to_json()["damaged_runs"].size(), 2u);
  EXPECT_EQ(a.to_json()["skipped_runs"].size(), 2u);
  // Alone, the broken run gives a one-line error.
  fs::remove_all(d / "good");
  fs::remove_all(d / "garbage");
  EXPECT_THROW(StudyAnalysis(d.string(), "", skip), InputError);
}

TEST(AnalysisInput, TooShortRunIsSkipped)
{
  const fs::path d = fresh("analysis_short");
  synthetic::Run r;
  r.time = {0., 1., 2., 3.};
  r.strain = {0., 1e-3, 2e-3, 3e-3};
  synthetic::write_run(d / "short", r);
  synthetic::Run good;
  synthetic::sample(
    good, [](double s) { return 0.01 * std::pow(s, 0.4); }, 1., 1e-4, 0.14);
  synthetic::write_run(d / "good", good);
  const StudyAnalysis a(d.string(), "", default_settings());
  ASSERT_EQ(a.runs().size(), 1u);
  ASSERT_EQ(a.skipped().size(), 1u);
  EXPECT_EQ(a.skipped()[0].first, "short");
  // Three states with positive strain, and the rule says why it is not enough.
  EXPECT_NE(a.skipped()[0].second.find("fewer than 8 recorded states with positive strain (3)"), std::string::npos)
    << a.skipped()[0].second;
  EXPECT_EQ(a.to_json()["skipped_runs"].size(), 1u);
  // Alone, it is an error that says there is nothing to analyse.
  fs::remove_all(d / "good");
  EXPECT_THROW(StudyAnalysis(d.string(), "", default_settings()), InputError);
}

TEST(AnalysisTables, CurvesCarryTheMicrostructureRatios)
{
  // A 3-D run with N_mean = 0.5 (1 - eps), N_std = 0.3, z_c = 6 + 10 eps, a_mean = 1e-5 (1 + eps):
  // curves/<run>.csv holds N/N_0, sigma_N/N_0, z_c and a/r (r = 40 um) at every state.
  const fs::path d = fresh("analysis_tables");
  synthetic::Run r;
  synthetic::sample(
    r, [](double s) { return 0.01 * std::pow(s, 0.4); }, 1., 1e-3, 0.1);
  for (double e : r.strain)
    {
      r.porosity.push_back(0.4 - 3 * e);
      r.extra["N_mean"].push_back(0.5 * (1 - e));
      r.extra["N_std"].push_back(0.3);
      r.extra["coordination_without_rattlers"].push_back(6 + 10 * e);
      r.extra["grain_grain/a_mean"].push_back(1e-5 * (1 + e));
    }
  synthetic::write_run(d / "run", r);
  const StudyAnalysis a(d.string(), "", default_settings());
  write_analysis_tables(a, (d / "out").string());
  std::ifstream in(d / "out" / "curves" / "run.csv");
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header, "time [s],strain [1],strain_smoothed [1],porosity [1],strain_rate [1/s],local_exponent [1],"
                    "z_c [1],N_over_N0 [1],sigma_N_over_N0 [1],a_over_r [1]");
  std::size_t rows = 0;
  while (std::getline(in, line))
    {
      std::vector<double> v;
      std::stringstream s(line);
      for (std::string c; std::getline(s, c, ',');) v.push_back(c.empty() ? NAN : std::stod(c));
      ASSERT_EQ(v.size(), 10u) << line;
      const double e = r.strain[rows++];
      EXPECT_NEAR(v[6], 6 + 10 * e, 1e-4);
      EXPECT_NEAR(v[7], 1 - e, 1e-5);
      EXPECT_NEAR(v[8], 0.6, 1e-5);
      EXPECT_NEAR(v[9], 0.25 * (1 + e), 1e-5);
      if (e > 0)
        {
          EXPECT_NEAR(v[4] / (0.4 * e / v[0]), 1., 1e-6);
        }  // rate = xi eps / t
    }
  EXPECT_EQ(rows, r.time.size());
  for (const char *f : {"analysis.json", "table2.md", "runs.csv", "apparent_parameters.csv", "classic_law.csv"})
    EXPECT_TRUE(fs::exists(d / "out" / f)) << f;
}

TEST(PaperComparison, EntriesCarryPaperOursAndTheDifference)
{
  // A 3-D and a 1-D isostatic run at 873 K, 80 MPa, 40 um, the chain twice as fast: the time
  // ratio 3d / 1d_isostatic at 14 % strain is 2. A pack preparation's dry compaction gives
  // Table 1.
  const fs::path d = fresh("analysis_paper_comparison");
  for (const auto &[geometry, k] : {std::pair<std::string, double>{"3d", 1e-3}, {"1d_isostatic", 2e-3}})
    {
      synthetic::Run r;
      r.geometry = geometry;
      synthetic::sample(
        r, [](double s) { return 0.01 * std::pow(s, 0.4); }, k, 1e-2, 0.15);
      synthetic::write_run(d / geometry, r);
    }
  fs::create_directories(d / "pack");
  const nlohmann::json record = {{"target_pressure", 80e6},
                                 {"porosity", 0.3934},
                                 {"contacts", 871},
                                 {"coordination", 6.483},
                                 {"a_grain_grain", {{"mean", 4.642e-6}, {"std", 1.358e-6}}},
                                 {"a_grain_wall", {{"mean", 5.252e-6}, {"std", 1.613e-6}}},
                                 {"N", {{"mean", 0.4331}, {"std", 0.3285}}}};
  synthetic::write_text(
    d / "pack" / "summary.json",
    nlohmann::json({{"command", "aggregate"}, {"task", "prepare"}, {"dry_compaction", {record}}}).dump());
  pscreep::HDF5File((d / "pack" / "results.h5").string(), pscreep::HDF5File::Mode::create).write("/x", {1.}, "1");

  const StudyAnalysis a(d.string(), "", default_settings());
  ASSERT_EQ(a.preparation_directories().size(), 1u);
  const nlohmann::json c = paper_comparison(a, a.preparation_directories());
  ASSERT_EQ(c["table2"].size(), 30u);  // 5 quantities x (3 geometries x 2 f_r)
  for (const auto &e : c["table2"])
    if (e["quantity"] == "xi_late" && e["geometry"] == "3d" && e["film_retardation"] == 1.)
      {
        EXPECT_DOUBLE_EQ(e["paper"].get<double>(), 0.43);
        EXPECT_DOUBLE_EQ(e["paper_uncertainty"].get<double>(), 0.05);
        EXPECT_NEAR(e["ours"].get<double>(), 0.4, 1e-6);
        EXPECT_NEAR(e["difference"].get<double>(), 0.4 - 0.43, 1e-6);
        EXPECT_TRUE(e["within_uncertainty"].get<bool>());  // |-0.03| <= hypot(0.05, ~0)
      }
    else if (e["geometry"] == "1d_oedometric")
      {
        EXPECT_TRUE(e["ours"].is_null());  // no such run
      }
  bool ratio_seen = false;
  for (const auto &e : c["time_to_14_percent_ratios"])
    if (e["ratio"] == "3d / 1d_isostatic (f_r = 1)")
      {
        ratio_seen = true;
        EXPECT_NEAR(e["paper"].get<double>(), 4640. / 4070., 1e-12);
        EXPECT_NEAR(e["ours"].get<double>(), 2., 2e-3);
      }
    else if (e["ratio"] == "3d / 1d_isostatic (f_r = 0.001)")
      {
        EXPECT_NE(e["note"].get<std::string>().find("no run"), std::string::npos);
      }
  EXPECT_TRUE(ratio_seen);
  // Table 1 at 80 MPa: 7 quantities; a in um.
  ASSERT_EQ(c["table1"].size(), 7u);
  for (const auto &e : c["table1"])
    {
      EXPECT_DOUBLE_EQ(e["pressure_Pa"].get<double>(), 80e6);
      if (e["quantity"] == "a_grain_wall")
        {
          EXPECT_NEAR(e["ours"].get<double>(), 5.252, 1e-9);
          EXPECT_NEAR(e["our_std"].get<double>(), 1.613, 1e-9);
          EXPECT_DOUBLE_EQ(e["paper"].get<double>(), 9.4);
          EXPECT_NEAR(e["difference"].get<double>(), 5.252 - 9.4, 1e-9);
        }
      if (e["quantity"] == "N_std")
        {
          EXPECT_NEAR(e["ours"].get<double>(), 0.3285, 1e-12);
        }
    }
  // The Markdown of table2.md holds the three tables.
  const std::string md = paper_comparison_markdown(c);
  for (const char *s : {"Against the paper's Table 2", "Times to 14 % strain", "Against the paper's Table 1"})
    EXPECT_NE(md.find(s), std::string::npos) << s;
}
