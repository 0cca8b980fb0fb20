// The eq. 7 error report: how far each law of a list (eq. 7 with its default coefficients, the
// calibrated law and any compared law, calibration/compared_laws.h) is from the contact FEM,
// case by case, over the fitted matrix and over the held-out validation cases, all on the same
// cases and levels. A law is a rate law and the flat geometry of its one-contact model.
//   time error   the aggregate's one-contact model (rate law + Digby + the law's flat geometry,
//                at the same N, from the same state) against the FEM: the time to reach given
//                levels of total centre convergence (what the fit minimises);
//   rate error   the rate law at the FEM's own a and N vs the FEM's d(Delta u)/dt (a diagnostic:
//                where in the evolution the form errs).
#pragma once

#include "calibration_case.h"

#include "../laws/eq7_rate_law.h"

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

namespace pscreep
{
  class HDF5File;
}  // namespace pscreep

namespace pscreep::calibration
{
  struct LawComparison
  {
    std::vector<double> rate;                 // eq. 7 at the FEM's (a, N), m/s
    std::vector<double> relative_error;       // rate / FEM rate - 1
    Eq7Trajectory trajectory;                 // the one-contact model under the law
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
    std::vector<LawComparison> laws;              // in the order of ErrorReport::laws
  };

  /// One law of the report.
  struct ReportedLaw
  {
    /// Its name in summary.json, report.h5 and the tables: eq7_default, eq7_calibrated, or the
    /// key of a compared law.
    std::string key;
    std::shared_ptr<const RateLaw> law;
    std::shared_ptr<const FlatGeometry> geometry;  // of its one-contact model
    /// What summary.json says of it besides the errors ("laws"): where it comes from, its file.
    nlohmann::json about = nlohmann::json::object();
  };
  /// `law` not owned: it must outlive the report.
  ReportedLaw reported_law(const std::string &key, const RateLaw &law, const FlatGeometry &geometry);

  struct ErrorReport
  {
    std::vector<double> convergence_fractions;  // report levels of the centre convergence / R
    std::vector<ReportedLaw> laws;              // the first two: eq7_default, eq7_calibrated
    std::vector<CaseReport> cases;              // fitted
    std::vector<CaseReport> validation;         // held out
  };

  /// Levels beyond a case's FEM run are skipped for that case (-1 / NaN, "-" in the tables).
  ErrorReport make_error_report(const std::vector<CalibrationCase> &cases, const std::vector<ContactRunSeries> &series,
                                const std::vector<CalibrationCase> &validation_cases,
                                const std::vector<ContactRunSeries> &validation_series, const Material &material,
                                const std::vector<ReportedLaw> &laws, const std::vector<double> &convergence_fractions);

  void write_error_report_h5(const ErrorReport &r, HDF5File &h5);
  /// Machine-readable summary: `laws` (key, rate law, flat geometry, origin), `matrix` and
  /// `validation` (per law: max / median / worst case over all levels, and per level),
  /// `cases` and `validation_cases` (per case and law).
  nlohmann::json error_report_summary(const ErrorReport &r);
  /// A Markdown page with the tables (the plots are added by scripts/plot_eq7_report.py).
  std::string error_report_markdown(const ErrorReport &r, const nlohmann::json &summary);
}  // namespace pscreep::calibration
