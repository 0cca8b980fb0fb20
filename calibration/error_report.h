// The eq. 7 error report: how far eq. 7 (default and calibrated coefficients) is from the
// contact FEM, case by case and over the whole matrix.
//   rate error        eq. 7 at the FEM's own a and N vs the FEM rate, over the evolution;
//   trajectory error  Delta u(t) of eq. 7 + Digby + cap geometry integrated alone vs the FEM:
//                     the time to reach given Delta u, both ways.
#pragma once

#include "calibration_case.h"

#include "../laws/eq7_rate_law.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace pscreep
{
  class HDF5File;

  struct LawComparison
  {
    std::vector<double> rate;            // eq. 7 at the FEM's (a, N), m/s
    std::vector<double> relative_error;  // rate / FEM rate - 1
    Eq7Trajectory trajectory;            // eq. 7 alone
    std::vector<double> time_to_delta_u;  // s, at the report levels (-1: not reached)
    std::vector<double> time_error;       // t_eq7 / t_FEM - 1 at the levels
    double max_abs_rate_error = 0., median_abs_rate_error = 0.;
    double worst_delta_u = 0., worst_contact_radius = 0.;  // where |rate error| is largest, m
  };

  struct CaseReport
  {
    CalibrationCase c;
    ContactRunSeries fem;
    std::vector<double> fem_time_to_delta_u;  // s
    LawComparison default_law, calibrated_law;
  };

  struct ErrorReport
  {
    std::vector<double> delta_u_fractions;  // report levels of Delta u / R
    std::vector<CaseReport> cases;
  };

  /// `delta_u_fractions`: report levels of Delta u / R (levels beyond a case's FEM run are
  /// skipped for that case, -1 in the tables).
  ErrorReport make_error_report(const std::vector<CalibrationCase> &cases,
                                const std::vector<ContactRunSeries> &series, const Material &material,
                                const Eq7RateLaw &default_law, const Eq7RateLaw &calibrated_law,
                                const std::vector<double> &delta_u_fractions);

  void write_error_report_h5(const ErrorReport &r, HDF5File &h5);
  /// Machine-readable summary: per case and over the matrix (max / median / worst case).
  nlohmann::json error_report_summary(const ErrorReport &r);
  /// A Markdown page with the tables (the plots are added by scripts/plot_eq7_report.py).
  std::string error_report_markdown(const ErrorReport &r, const nlohmann::json &summary,
                                    const std::string &default_law, const std::string &calibrated_law);
}  // namespace pscreep
