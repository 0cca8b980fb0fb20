// One creep run as the analysis sees it: its conditions (geometry, T, p_c, f_r, mean grain
// radius) as the run recorded them in summary.json ("conditions"), and its dense time
// series (time, strain, porosity if recorded, microstructure if recorded) from results.h5.
// Works for `pscreep aggregate` (Task = creep) and `pscreep chain` run directories.
#pragma once

#include "../common/creep_conditions.h"
#include "../common/input_error.h"

#include <map>
#include <string>
#include <vector>

namespace pscreep::analysis
{
  struct CreepRun
  {
    std::string name;  // the run directory relative to the study directory
    std::string directory;
    CreepConditions conditions;
    std::vector<double> time, strain, porosity;  // porosity empty for 1-D chains
    /// Microstructure series of 3-D runs (coordination_without_rattlers, N_mean, N_std,
    /// grain_grain/a_mean), each as long as `time`; empty for runs that do not record them.
    std::map<std::string, std::vector<double>> microstructure;
  };

  /// A run directory that is an aggregate run of another task (a study's pack preparation):
  /// skipped by the analysis like an unreadable run, but expected, so not warned about.
  struct NotACreepRun : InputError
  {
    using InputError::InputError;
  };

  /// A creep run whose files are damaged: summary.json or results.h5 missing, unreadable or
  /// failing its checksum, a dataset missing, series of unequal length, a time that decreases
  /// or is not a number. The analysis stops at it unless told to skip damaged runs.
  struct DamagedRun : InputError
  {
    using InputError::InputError;
  };

  /// Reads a run directory; throws DamagedRun (see above), NotACreepRun, or InputError for a
  /// run that is intact but cannot be analysed (another command's run, too short a series).
  CreepRun read_creep_run(const std::string &directory, const std::string &name);

  /// Every directory under `study_directory` (depth <= 3, sorted) that holds summary.json and
  /// results.h5, except those under `excluded` (the analysis output).
  std::vector<std::string> find_run_directories(const std::string &study_directory, const std::string &excluded);
}  // namespace pscreep::analysis
