// The laws an error report compares besides eq. 7 with its default coefficients and the
// calibrated law of the run (`Report/Compared laws`), on the same cases and levels. Each entry
// of the list is either
//   a form to fit:  a registered `Rate law/Model`, optionally "with" a registered `Flat
//                   geometry/Model` (its parameters from section Flat geometry; without: the
//                   run's geometry), e.g. "eq7 stress shape with effective flat"; fitted from its
//                   default coefficients by the run's fit (calibration/calibration_fit.h) on the
//                   run's calibration cases; key "fit_<entry>" (words joined by _); parameters
//                   that the fit keeps fixed may follow the law's or the geometry's name in
//                   parentheses, "Entry = value" separated by ';' (the others: the law's defaults,
//                   the section's geometry), e.g. "eq7 stress shape (Shape decay exponent = 3) with
//                   effective flat (Prepared flat share = 0.5)";
//   a law file:     a calibrated law file (*.json), evaluated as it is with the geometry it
//                   records; key "file_<file name without .json>".
// A new rate law or geometry is one new file in laws/; it is comparable by its name.
#pragma once

#include "error_report.h"

#include "../common/flat_geometry.h"
#include "../common/rate_law.h"

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

namespace pscreep::calibration
{
  struct CalibrationParameters;

  struct ComparedLawSetting
  {
    std::string entry;  // as the input gives it
    std::string key;    // in summary.json, report.h5 and the tables
    /// A law file's path (its law evaluated), or empty (the form is fitted).
    std::string law_file;
    /// The form to fit from its default coefficients (null: eq7), or the law of the file.
    std::shared_ptr<const RateLaw> law;
    /// The geometry of the form (null: the run's), or the file's.
    std::shared_ptr<const FlatGeometry> geometry;
  };

  /// The entries of `Report/Compared laws` (comma-separated), checked: the names registered,
  /// the files readable, every key once. InputError naming the parameter.
  std::vector<ComparedLawSetting> compared_law_settings(const std::string &list,
                                                        const FlatGeometryParameters &geometry);

  /// The compared laws of `settings`, in their order: each form fitted on settings.cases (the
  /// first settings.cases.size() of `series`), its calibrated law file written to
  /// `law_directory`/<key>.json with `provenance`; each law file read.
  std::vector<ReportedLaw> compared_laws(const CalibrationParameters &settings,
                                         const std::vector<ContactRunSeries> &series, const std::string &law_directory,
                                         const nlohmann::json &provenance);
}  // namespace pscreep::calibration
