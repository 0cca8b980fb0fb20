// `pscreep analyze <study dir>`: the constitutive analysis of every creep run under a
// directory (docs/analysis.md).
#pragma once

#include "study_analysis.h"
#include "../common/command.h"
#include "../common/parameters.h"

#include <memory>
#include <string>

namespace pscreep::analysis
{
  std::unique_ptr<Command> make_analyze_command();

  /// The `Analysis` section (also for a study file whose driver analyses at the end), bound
  /// to the members (common/parameters.h).
  struct AnalysisInput
  {
    NumberList strain_levels{"0.005, 0.01, 0.02, 0.05, 0.1, 0.14"};
    NumberList early_window{"0.001, 0.01"};
    StudyAnalysisParameters settings;  // smoothing, late window, classic law
    bool figures = true;

    void add_parameters(dealii::ParameterHandler &prm);
    /// The analysis settings, validated (throws InputError).
    StudyAnalysisParameters validated() const;
  };

  /// Analyses every creep run under `study_directory` with the settings `in` and writes the
  /// tables, figures and page into `output_directory` (docs/analysis.md), with `prm` as its
  /// parameters.prm. Throws InputError (nothing written) if there is no usable run or a
  /// setting is invalid, or at a damaged run unless `skip_damaged` (then it is listed).
  /// `overwrite`: --overwrite for the output directory; `only_runs`: the runs (names relative to
  /// the study) to analyse, if not all.
  void analyze_study(const dealii::ParameterHandler &prm, const AnalysisInput &in, const std::string &study_directory,
                     const std::string &output_directory, bool skip_damaged = false, bool overwrite = false,
                     const std::vector<std::string> &only_runs = {});
}  // namespace pscreep::analysis
