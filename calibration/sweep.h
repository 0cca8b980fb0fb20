// The calibration sweep: every case of the matrix is one contact evolution, cached as one
// HDF5 file in the sweep's directory so that re-fitting and re-reporting never re-run the FEM
// and a killed sweep resumes where it stopped. Cases are handed out to the MPI ranks by their
// expected cost, longest first (common/work_distribution.h; mpirun -np P pscreep calibrate
// ...); each rank writes only its own case files, and no result depends on the number of ranks.
#pragma once

#include "calibration_case.h"

#include <mpi.h>

#include <ostream>
#include <string>
#include <vector>

namespace pscreep::calibration
{
  struct SweepResult
  {
    std::vector<ContactRunSeries> series;   // in the order of the cases
    unsigned int computed = 0, reused = 0;  // over all ranks
  };

  /// `fem_key` identifies the FEM settings (mesh, tolerances, material): a cached case with
  /// another key is computed again. Throws ConvergenceError (on every rank) if any case failed;
  /// the cases that succeeded stay cached.
  SweepResult run_sweep(const std::vector<CalibrationCase> &cases, const CaseRunner &runner,
                        const std::string &cache_directory, const std::string &fem_key, MPI_Comm comm,
                        std::ostream &log);

  /// Whether a case cached under `stored` holds what `current` would compute: equal keys but
  /// for the limits that do not change a finished case (Time stepping/Maximum number of steps,
  /// Checkpoint interval; only finished cases are cached), so raising a step limit for the
  /// cases that hit it keeps the others.
  bool fem_keys_match(const std::string &stored, const std::string &current);

  /// Reads every case of the matrix from the cache (throws InputError naming the first missing one).
  std::vector<ContactRunSeries> read_cached_cases(const std::vector<CalibrationCase> &cases,
                                                  const std::string &cache_directory);

  std::string case_file(const std::string &cache_directory, const CalibrationCase &c);

  /// Expected wall time of a case's FEM evolution, relative to a grain-grain case with a fast
  /// film at R = 40 um, N = 0.5 N: (R / 40 um)^(4/3) (N / 0.5 N)^(-2/3) (the steps at the
  /// increment limit), x2.5 for a grain-wall contact, x2 for a slow film (f_r < 0.1); fitted to
  /// the 40 cases of examples/calibration_quartz_wide.prm (docs/calibration.md). T and the
  /// initial flat are not modelled.
  double expected_case_cost(const CalibrationCase &c);

}  // namespace pscreep::calibration
