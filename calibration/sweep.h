// The calibration sweep: every case of the matrix is one contact evolution, cached as one
// HDF5 file in the sweep's directory so that re-fitting and re-reporting never re-run the FEM
// and a killed sweep resumes where it stopped. Cases are distributed round-robin over the MPI
// ranks (mpirun -np P pscreep calibrate ...); each rank writes only its own case files.
#pragma once

#include "calibration_case.h"

#include <mpi.h>

#include <ostream>
#include <string>
#include <vector>

namespace pscreep
{
  struct SweepResult
  {
    std::vector<ContactRunSeries> series;  // in the order of the cases
    unsigned int computed = 0, reused = 0;  // over all ranks
  };

  /// `fem_key` identifies the FEM settings (mesh, tolerances, material): a cached case with
  /// another key is computed again. Throws ConvergenceError (on every rank) if any case failed;
  /// the cases that succeeded stay cached.
  SweepResult run_sweep(const std::vector<CalibrationCase> &cases, const CaseRunner &runner,
                        const std::string &cache_directory, const std::string &fem_key,
                        MPI_Comm comm, std::ostream &log);

  /// Reads every case of the matrix from the cache (throws InputError naming the first missing one).
  std::vector<ContactRunSeries> read_cached_cases(const std::vector<CalibrationCase> &cases,
                                                  const std::string &cache_directory);

  std::string case_file(const std::string &cache_directory, const CalibrationCase &c);
}  // namespace pscreep
