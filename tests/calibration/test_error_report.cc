// The error report against a known answer: the "FEM" series is eq. 7 with alpha = 1.4,
// beta = 0.09 along the Digby/cap geometry, so the default law's rate error is known in
// closed form at every point and the calibrated law (the truth) has none, neither in rate nor
// in the time to reach a level of centre convergence. Compared laws with known errors (the
// truth slowed by a constant factor, times a stress-shape factor, on another geometry; a form
// fitted by the report itself) appear in every block of the report with those errors.
#include "../../calibration/compared_laws.h"
#include "../../calibration/error_report.h"
#include "../../calibration/report_writer.h"
#include "../../common/hdf5_file.h"
#include "../../common/input_error.h"
#include "../../laws/effective_flat_geometry.h"
#include "../../laws/stress_shape_rate_law.h"
#include "eq7_stand_in.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace pscreep;
using namespace pscreep::laws;
using namespace pscreep::calibration;

namespace
{
  const Material quartz;
  const Eq7RateLaw truth(1.4, 0.09);

  ContactRunSeries stand_in(const CalibrationCase &c)
  {
    return pscreep_test::eq7_stand_in(c, quartz, truth, 0.06, 1e-9);
  }
}  // namespace

TEST(ErrorReport, KnownErrorsOfTheDefaultAndCalibratedLaws)
{
  CalibrationParameters s;
  s.cases =
    case_matrix({ContactFamily::grain_grain, ContactFamily::grain_wall}, {40e-6}, {0.5}, {0.}, {873.}, {1., 1e-3});
  s.report_convergence_fractions = {0.01, 0.03, 0.5};  // of the centre convergence / R
  std::vector<ContactRunSeries> series;
  for (const auto &c : s.cases) series.push_back(stand_in(c));
  const Eq7RateLaw default_law;
  const ErrorReport r = make_error_report(s.cases, series, {}, {}, quartz,
                                          {reported_law("eq7_default", default_law, default_flat_geometry()),
                                           reported_law("eq7_calibrated", truth, default_flat_geometry())},
                                          s.report_convergence_fractions);
  ASSERT_EQ(r.cases.size(), 4u);
  for (const CaseReport &c : r.cases)
    {
      const ContactKinetics k = quartz.kinetics(c.c.conditions.temperature, c.c.conditions.film_retardation);
      for (std::size_t j = 0; j < c.fem.time.size(); j += 7)
        {
          const double a = c.fem.contact_radius[j], N = c.fem.force;
          const double expected = Eq7RateLaw().convergence_rate(k, N, a) / truth.convergence_rate(k, N, a) - 1.;
          EXPECT_NEAR(c.laws[0].relative_error[j], expected, 1e-12);
          EXPECT_NEAR(c.laws[1].relative_error[j], 0., 1e-12);
        }
      EXPECT_GT(c.laws[0].max_abs_rate_error, 0.05);
      // trajectories: the calibrated law is the truth, to the integration tolerance
      for (std::size_t l = 0; l < 2; ++l) EXPECT_NEAR(c.laws[1].time_error[l], 0., 1e-4) << c.c.id();
      // the default law (alpha = 1 < 1.4) dissolves faster at small contacts: it is early
      EXPECT_LT(c.laws[0].time_error[0], 0.) << c.c.id();
      EXPECT_TRUE(std::isnan(c.laws[0].time_error[2]));  // 0.5 R is beyond the run
      EXPECT_EQ(c.fem_time_to_convergence[2], -1.);
    }
  const auto summary = error_report_summary(r);
  EXPECT_FALSE(summary.contains("validation"));  // no held-out cases
  EXPECT_LT(summary["matrix"]["eq7_calibrated"]["max_abs_time_error"].get<double>(), 1e-4);
  EXPECT_LT(summary["matrix"]["eq7_calibrated"]["max_abs_rate_error"].get<double>(), 1e-12);
  EXPECT_GT(summary["matrix"]["eq7_default"]["max_abs_rate_error"].get<double>(), 0.05);

  // The written report: HDF5 with units, summary.json, report.md (figures if python3 is there).
  std::filesystem::remove_all("report_test");
  write_error_report("report_test", s, series, truth);
  HDF5File h5("report_test/report.h5", HDF5File::Mode::read_only);
  const std::string g = "/cases/" + s.cases[0].id();
  EXPECT_EQ(h5.read(g + "/eq7_default/relative_rate_error").size(), series[0].time.size());
  EXPECT_EQ(h5.read_attribute(g + "/fem/time", "units"), "s");
  std::ifstream md("report_test/report.md");
  std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("Summary over the fitted matrix"), std::string::npos);
  EXPECT_NE(text.find(s.cases[3].id()), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists("report_test/summary.json"));
}

namespace
{
  std::string text_of(const std::string &file)
  {
    std::ifstream in(file);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
}  // namespace

TEST(ErrorReport, ComparedLawsInEveryBlockWithTheirKnownErrors)
{
  CalibrationParameters s;
  s.cases = case_matrix({ContactFamily::grain_grain, ContactFamily::grain_wall}, {40e-6}, {0.5}, {0.}, {873.}, {1.});
  s.validation_cases = case_matrix({ContactFamily::grain_grain}, {40e-6}, {0.5}, {0.}, {873.}, {1e-3});
  s.report_convergence_fractions = {0.01, 0.03, 0.5};  // 0.5 R: beyond every run
  std::vector<ContactRunSeries> series, validation;
  for (const auto &c : s.cases) series.push_back(stand_in(c));
  for (const auto &c : s.validation_cases) validation.push_back(stand_in(c));

  // slow: the truth with alpha and beta x 1.25, every rate / 1.25 along the same path, so the rate
  // error is -0.2 and the time error +0.25 exactly; shape: the truth x s(a0/a) (rate error
  // s - 1, known from the series' own flat, time error in (1/s_H - 1, 0)); flat: the truth on the
  // effective flat (the same rate at the same Delta u, but more convergence per Delta u: early).
  const Eq7RateLaw default_law, slow(1.4 * 1.25, 0.09 * 1.25);
  const StressShapeRateLaw shape(truth, 1.5, 2.);
  const EffectiveFlatGeometry flat(0.7);
  const FlatGeometry &cap = default_flat_geometry();
  const std::vector<ReportedLaw> laws = {reported_law("eq7_default", default_law, cap),
                                         reported_law("eq7_calibrated", truth, cap), reported_law("slow", slow, cap),
                                         reported_law("shape", shape, cap), reported_law("flat", truth, flat)};
  const ErrorReport r =
    make_error_report(s.cases, series, s.validation_cases, validation, quartz, laws, s.report_convergence_fractions);
  ASSERT_EQ(r.validation.size(), 1u);
  double shape_max = 0.;  // max |s - 1| over the fitted cases' steps
  for (const std::vector<CaseReport> *block : {&r.cases, &r.validation})
    for (const CaseReport &c : *block)
      {
        ASSERT_EQ(c.laws.size(), 5u);
        for (std::size_t j = 0; j < c.fem.time.size(); ++j)
          {
            EXPECT_NEAR(c.laws[2].relative_error[j], -0.2, 1e-12);
            const double a0 = c.fem.flat_radius[j], a = c.fem.contact_radius[j];
            const double s_minus_1 = 0.5 * (1. - (a0 / a) * (a0 / a));  // s_H + (1 - s_H) x^2 - 1
            EXPECT_NEAR(c.laws[3].relative_error[j], s_minus_1, 1e-9) << c.c.id() << " " << j;
            EXPECT_NEAR(c.laws[4].relative_error[j], 0., 1e-12);
            if (block == &r.cases) shape_max = std::max(shape_max, std::abs(s_minus_1));
          }
        for (std::size_t l = 0; l < 2; ++l)
          {
            EXPECT_NEAR(c.laws[2].time_error[l], 0.25, 2e-4) << c.c.id();
            EXPECT_LT(c.laws[3].time_error[l], 0.) << c.c.id();
            EXPECT_GT(c.laws[3].time_error[l], 1. / 1.5 - 1.) << c.c.id();
            EXPECT_LT(c.laws[4].time_error[l], -1e-3) << c.c.id();
          }
        for (const LawComparison &l : c.laws) EXPECT_TRUE(std::isnan(l.time_error[2]));
      }

  const auto summary = error_report_summary(r);
  ASSERT_EQ(summary["laws"].size(), 5u);
  for (std::size_t k = 0; k < laws.size(); ++k) EXPECT_EQ(summary["laws"][k]["key"], laws[k].key);
  EXPECT_EQ(summary["laws"][4]["flat_geometry"], flat.description());
  EXPECT_EQ(summary["laws"][3]["rate_law"], shape.description());
  for (const char *block : {"matrix", "validation"})
    {
      const auto &m = summary[block];
      ASSERT_EQ(m.size(), 5u) << block;
      for (const ReportedLaw &law : laws)
        {
          for (const char *key : {"max_abs_time_error", "median_abs_time_error", "worst_time_case",
                                  "max_abs_rate_error", "median_abs_rate_error", "worst_rate_case", "per_level"})
            EXPECT_TRUE(m[law.key].contains(key)) << block << " " << law.key << " " << key;
          ASSERT_EQ(m[law.key]["per_level"].size(), 3u);
          EXPECT_TRUE(m[law.key]["per_level"][2]["max_abs_time_error"].is_null());  // no case reaches 0.5 R
          EXPECT_EQ(m[law.key]["per_level"][2]["cases"], 0);
        }
      EXPECT_NEAR(m["slow"]["max_abs_rate_error"].get<double>(), 0.2, 1e-12);
      EXPECT_NEAR(m["slow"]["median_abs_rate_error"].get<double>(), 0.2, 1e-12);
      EXPECT_NEAR(m["slow"]["max_abs_time_error"].get<double>(), 0.25, 2e-4);
      EXPECT_NEAR(m["slow"]["median_abs_time_error"].get<double>(), 0.25, 2e-4);
      for (std::size_t l = 0; l < 2; ++l)
        {
          EXPECT_NEAR(m["slow"]["per_level"][l]["max_abs_time_error"].get<double>(), 0.25, 2e-4);
          EXPECT_NEAR(m["slow"]["per_level"][l]["median_abs_time_error"].get<double>(), 0.25, 2e-4);
          EXPECT_EQ(m["slow"]["per_level"][l]["cases"], std::string(block) == "matrix" ? 2 : 1);
        }
      EXPECT_LT(m["flat"]["max_abs_rate_error"].get<double>(), 1e-12);
      EXPECT_LT(m["eq7_calibrated"]["max_abs_time_error"].get<double>(), 1e-4);
    }
  EXPECT_NEAR(summary["matrix"]["shape"]["max_abs_rate_error"].get<double>(), shape_max, 1e-9);
  EXPECT_EQ(summary["validation"]["slow"]["worst_time_case"], s.validation_cases[0].id());
  for (const auto &c : summary["cases"])
    for (const ReportedLaw &law : laws) EXPECT_EQ(c[law.key]["time_error"].size(), 3u) << law.key;

  // report.h5: a group per case and law; report.md: every law in every block
  std::filesystem::remove_all("report_compared");
  std::filesystem::create_directories("report_compared");
  {
    HDF5File h5("report_compared/report.h5", HDF5File::Mode::create);
    write_error_report_h5(r, h5);
  }
  HDF5File h5("report_compared/report.h5", HDF5File::Mode::read_only);
  for (const ReportedLaw &law : laws)
    EXPECT_EQ(
      h5.read("/validation_cases/" + s.validation_cases[0].id() + "/" + law.key + "/relative_rate_error").size(),
      validation[0].time.size());
  const std::string md = error_report_markdown(r, summary);
  const std::vector<std::string> blocks = {"## Summary over the fitted matrix", "## Summary over the held-out",
                                           "## Fitted cases", "## Held-out validation cases", "## Figures"};
  for (std::size_t b = 0; b + 1 < blocks.size(); ++b)
    {
      const std::size_t from = md.find(blocks[b]), to = md.find(blocks[b + 1]);
      ASSERT_NE(from, std::string::npos) << blocks[b];
      const std::string block = md.substr(from, to - from);
      for (const ReportedLaw &law : laws)
        EXPECT_NE(block.find("| " + law.key + " |"), std::string::npos) << blocks[b] << ": " << law.key;
    }
  // the per-level table: the slow law's max / median at the first level
  EXPECT_NE(md.find("| slow | 25.0% / 25.0% | 25.0% / 25.0% | - |"), std::string::npos) << md;
}

// `Report/Compared laws`: forms by registered name (with a geometry), law files, bad entries;
// and a form fitted by the report itself on a stand-in of known coefficients.
TEST(ErrorReport, ComparedLawSettingsAndAFittedForm)
{
  dealii::ParameterHandler prm;
  FlatGeometryParameters geometry;
  geometry.add_parameters(prm);
  const auto c = compared_law_settings("eq7 stress shape with effective flat,  eq7 ", geometry);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].key, "fit_eq7_stress_shape_with_effective_flat");
  EXPECT_EQ(c[0].law->name(), "eq7 stress shape");
  EXPECT_EQ(c[0].geometry->description(), EffectiveFlatGeometry().description());  // the section's phi
  EXPECT_EQ(c[1].key, "fit_eq7");
  EXPECT_EQ(c[1].law, nullptr);       // eq7: the fit's own start
  EXPECT_EQ(c[1].geometry, nullptr);  // the run's
  EXPECT_TRUE(c[1].law_file.empty());
  EXPECT_TRUE(compared_law_settings("", geometry).empty());
  EXPECT_THROW(compared_law_settings("eq8", geometry), InputError);
  EXPECT_THROW(compared_law_settings("eq7 with round flat", geometry), InputError);
  EXPECT_THROW(compared_law_settings("eq7, eq7", geometry), InputError);
  EXPECT_THROW(compared_law_settings("no_such_law.json", geometry), InputError);

  CalibrationParameters s;
  s.cases =
    case_matrix({ContactFamily::grain_grain, ContactFamily::grain_wall}, {40e-6}, {0.5}, {0.}, {873.}, {1., 1e-3});
  s.report_convergence_fractions = {0.01, 0.03};
  s.samples_per_case = 12;
  s.compared_laws = {c[1]};
  std::vector<ContactRunSeries> series;
  for (const auto &k : s.cases) series.push_back(stand_in(k));
  std::filesystem::remove_all("report_fitted");
  const nlohmann::json summary = write_error_report("report_fitted", s, series, Eq7RateLaw(1.2, 0.1));
  ASSERT_EQ(summary["laws"].size(), 3u);
  const auto &fitted = summary["laws"][2];
  EXPECT_EQ(fitted["key"], "fit_eq7");
  EXPECT_NEAR(fitted["coefficients"]["alpha"].get<double>(), 1.4, 1.4e-3);
  EXPECT_NEAR(fitted["coefficients"]["beta"].get<double>(), 0.09, 0.09e-3);
  EXPECT_LT(summary["matrix"]["fit_eq7"]["max_abs_time_error"].get<double>(), 1e-3);
  EXPECT_GT(summary["matrix"]["eq7_calibrated"]["max_abs_time_error"].get<double>(), 0.05);  // not the truth
  EXPECT_TRUE(std::filesystem::exists("report_fitted/compared_laws/fit_eq7.json"));
  // the law file written is the law reported, and a law file can be compared as it is
  const auto from_file = compared_law_settings("report_fitted/compared_laws/fit_eq7.json", geometry);
  ASSERT_EQ(from_file.size(), 1u);
  EXPECT_EQ(from_file[0].key, "file_fit_eq7");
  EXPECT_EQ(from_file[0].law->description(), summary["laws"][2]["rate_law"].get<std::string>());
  EXPECT_NE(text_of("report_fitted/report.md").find("| fit_eq7 |"), std::string::npos);
}

TEST(ErrorReport, AComparedFormTakesFixedParametersInParentheses)
{
  dealii::ParameterHandler prm;
  FlatGeometryParameters geometry;
  geometry.add_parameters(prm);
  const auto c = compared_law_settings(
    "eq7 stress shape nonlinear film (Shape decay exponent = 3; Disc film fraction = 0.6) with effective flat "
    "(Prepared flat share = 0.5), eq7 (Transition exponent = 1.5), eq7 stress shape nonlinear film",
    geometry);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].key, "fit_eq7_stress_shape_nonlinear_film_shape_decay_exponent_3_disc_film_fraction_0_6_with_"
                      "effective_flat_prepared_flat_share_0_5");
  EXPECT_EQ(c[0].law->name(), "eq7 stress shape nonlinear film");
  EXPECT_EQ(rate_law_parameter(*c[0].law, "Shape decay exponent"), 3.);
  EXPECT_EQ(rate_law_parameter(*c[0].law, "Disc film fraction"), 0.6);
  EXPECT_EQ(rate_law_parameter(*c[0].law, "Hertz shape factor"), 1.5);  // the coefficients start at their defaults
  EXPECT_EQ(c[0].geometry->name(), "effective flat");
  EXPECT_EQ(flat_geometry_parameter(*c[0].geometry, "Prepared flat share"), 0.5);
  EXPECT_EQ(flat_geometry_parameter(*c[0].geometry, "Flat fraction"), EffectiveFlatGeometry::default_flat_fraction);
  ASSERT_NE(c[1].law, nullptr);  // eq7 with a parameter is no longer the fit's own start
  EXPECT_EQ(rate_law_parameter(*c[1].law, "Transition exponent"), 1.5);
  EXPECT_EQ(rate_law_json(*c[2].law),
            rate_law_json(*rate_law_from_json({{"model", "eq7 stress shape nonlinear film"}}, "t")));
  for (const char *bad : {"eq7 stress shape (Shape exponent)", "eq7 stress shape (Shape exponent = two)",
                          "eq7 stress shape (Shape exponent = inf)", "eq7 stress shape (Shape exponent = 2 m)",
                          "eq7 stress shape (No such entry = 1)", "eq7 stress shape (Shape exponent = 1",
                          "eq7 stress shape (Hertz shape factor = -1)", "eq7 with effective flat (Flat fraction = 2)",
                          "eq7 with effective flat (Shape exponent = 1)"})
    EXPECT_THROW(compared_law_settings(bad, geometry), InputError) << bad;
}
