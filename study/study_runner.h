// The runs of a study (study_plan.h), each executed by its command's own run() in its own
// directory under the study directory. Cache by settings: a directory whose
// parameters.prm equals the planned one (comment lines aside) and whose summary.json is
// complete is reused; one with a checkpoint resumes; any other is run again from scratch.
// Over MPI the pending runs are handed out by expected cost, longest first; the study
// directory is the only shared state.
#pragma once

#include "study_plan.h"

#include <mpi.h>

#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace pscreep::study
{
  enum class RunState
  {
    fresh,
    stale,
    resumable,
    complete,
    damaged  // finished, but a file fails its checksum: run again (a damaged pack is an error)
  };
  enum class RunStatus
  {
    none = 0,
    cached = 1,
    computed = 2,
    resumed = 3,
    failed = 4
  };
  std::string to_string(RunStatus s);

  struct StudyRecord
  {
    RunStatus status = RunStatus::none;
    double seconds = 0.;
    int rank = -1;
  };

  /// Surveys every run's directory, hands the pending runs out over the ranks of `comm`
  /// (longest first, the pack on rank 0 first), runs them (a failed run is reported by name
  /// in one line and does not stop the others) and gathers every run's record on every rank.
  std::vector<StudyRecord> run_study(const std::vector<PlannedRun> &runs, MPI_Comm comm, std::ostream &log,
                                     bool overwrite = false);

  /// Throws InputError if the study's pack preparation finished but its files are damaged:
  /// the 3-D runs made from it could not be told from those of a new one.
  void require_intact_pack(const std::vector<PlannedRun> &runs);
  /// Throws InputError, before any run is touched, if a planned run's directory holds a run made
  /// with other settings (a study never deletes a finished run), unless `overwrite`: then such
  /// runs are replaced (their manifest's files removed, docs/outputs.md).
  void require_no_replaced_runs(const std::vector<PlannedRun> &runs, bool overwrite);
}  // namespace pscreep::study
