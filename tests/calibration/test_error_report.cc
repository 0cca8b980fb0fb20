// The error report against a known answer: the "FEM" series is eq. 7 with alpha = 1.4,
// beta = 0.09 along the Digby/cap geometry, so the default law's rate error is known in
// closed form at every point and the calibrated law (the truth) has none, neither in rate nor
// in the time to reach a level of centre convergence.
#include "../../calibration/error_report.h"
#include "../../calibration/report_writer.h"
#include "../../common/hdf5_file.h"
#include "eq7_stand_in.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace pscreep;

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
  CalibrationSettings s;
  s.cases = case_matrix({ContactFamily::grain_grain, ContactFamily::grain_wall}, {40e-6}, {0.5}, {0.}, {873.}, {1., 1e-3});
  s.report_convergence_fractions = {0.01, 0.03, 0.5};  // of the centre convergence / R
  std::vector<ContactRunSeries> series;
  for (const auto &c : s.cases) series.push_back(stand_in(c));
  const ErrorReport r = make_error_report(s.cases, series, {}, {}, quartz, Eq7RateLaw(), truth, s.report_convergence_fractions);
  ASSERT_EQ(r.cases.size(), 4u);
  for (const CaseReport &c : r.cases)
    {
      const ContactKinetics k = quartz.kinetics(c.c.conditions.temperature, c.c.conditions.film_retardation);
      for (std::size_t j = 0; j < c.fem.time.size(); j += 7)
        {
          const double a = c.fem.contact_radius[j], N = c.fem.force;
          const double expected = Eq7RateLaw().convergence_rate(k, N, a) / truth.convergence_rate(k, N, a) - 1.;
          EXPECT_NEAR(c.default_law.relative_error[j], expected, 1e-12);
          EXPECT_NEAR(c.calibrated_law.relative_error[j], 0., 1e-12);
        }
      EXPECT_GT(c.default_law.max_abs_rate_error, 0.05);
      // trajectories: the calibrated law is the truth, to the integration tolerance
      for (std::size_t l = 0; l < 2; ++l) EXPECT_NEAR(c.calibrated_law.time_error[l], 0., 1e-4) << c.c.id();
      // the default law (alpha = 1 < 1.4) dissolves faster at small contacts: it is early
      EXPECT_LT(c.default_law.time_error[0], 0.) << c.c.id();
      EXPECT_TRUE(std::isnan(c.default_law.time_error[2]));  // 0.5 R is beyond the run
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
