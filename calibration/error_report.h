// The eq. 7 error report: how far eq. 7 (default and calibrated coefficients) is from the
// contact FEM, case by case, over the fitted matrix and over the held-out validation cases.
//   time error   the aggregate's one-contact model (eq. 7 + Digby + the flat geometry, the
//                cap by default, at the same N, from the same state) against the FEM: the time to reach given levels of
//                total centre convergence (what the fit minimises);
//   rate error   eq. 7 at the FEM's own a and N vs the FEM's d(Delta u)/dt (a diagnostic: where
//                in the evolution the form of eq. 7 errs).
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
    Eq7Trajectory trajectory;            // the one-contact model under the law
    std::vector<double> time_to_convergence;  // s, at the report levels (-1: not reached)
    std::vector<double> time_error;           // t_law / t_FEM - 1 at the levels (NaN: not reached)
    double max_abs_rate_error = 0., median_abs_rate_error = 0.;
    double worst_delta_u = 0., worst_contact_radius = 0.;  // where |rate error| is largest, m
  };

  struct CaseReport
  {
    CalibrationCase c;
    ContactRunSeries fem;
    std::vector<double> fem_time_to_convergence;  // s (-1: beyond the FEM run)
    std::vector<double> effective_flat_radius;    // per FEM step, m (calibration/effective_flat.h)
    LawComparison default_law, calibrated_law;
  };

  struct ErrorReport
  {
    std::vector<double> convergence_fractions;  // report levels of the centre convergence / R
    std::vector<CaseReport> cases;               // fitted
    std::vector<CaseReport> validation;          // held out
  };

  /// Levels beyond a case's FEM run are skipped for that case (-1 / NaN, "-" in the tables).
  ErrorReport make_error_report(const std::vector<CalibrationCase> &cases, const std::vector<ContactRunSeries> &series,
                                const std::vector<CalibrationCase> &validation_cases,
                                const std::vector<ContactRunSeries> &validation_series, const Material &material,
                                const RateLaw &default_law, const RateLaw &calibrated_law,
                                const std::vector<double> &convergence_fractions,
                                const FlatGeometry &geometry = default_flat_geometry());

  void write_error_report_h5(const ErrorReport &r, HDF5File &h5);
  /// Machine-readable summary: `matrix` and `validation` (per law: max / median / worst case),
  /// `cases` and `validation_cases` (per case and law).
  nlohmann::json error_report_summary(const ErrorReport &r);
  /// A Markdown page with the tables (the plots are added by scripts/plot_eq7_report.py).
  std::string error_report_markdown(const ErrorReport &r, const nlohmann::json &summary,
                                    const std::string &default_law, const std::string &calibrated_law,
                                    const std::string &geometry = "cap (truncated spheres)");
}  // namespace pscreep
