// `pscreep analyze <study dir>`: the constitutive analysis of every creep run under a
// directory (docs/analysis.md).
#pragma once

#include "../common/command.h"

#include <memory>
#include <string>

namespace pscreep
{
  std::unique_ptr<Command> make_analyze_command();

  /// The `Analysis` section (also for a study file whose driver analyses at the end).
  void declare_analysis_parameters(dealii::ParameterHandler &prm);
  /// Validates the `Analysis` settings of `prm` (throws InputError).
  void check_analysis_parameters(dealii::ParameterHandler &prm);
  /// Analyses every creep run under `study_directory` with the `Analysis` settings of `prm`
  /// and writes the tables, figures and page into `output_directory` (docs/analysis.md).
  /// Throws InputError (nothing written) if there is no usable run or a setting is invalid.
  void analyze_study(dealii::ParameterHandler &prm, const std::string &study_directory,
                     const std::string &output_directory);
}
