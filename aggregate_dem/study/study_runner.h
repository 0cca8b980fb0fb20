// The runs of a study as runs of the existing commands: each planned run is the parameter
// set of `pscreep aggregate` (3-D creep, or the one pack preparation) or `pscreep chain`,
// copied from the study file and set by the matrix, executed by that command's own run() in
// its own directory under the study directory. Cache by settings: a directory whose
// parameters.prm equals the planned one (comment lines aside) and whose summary.json is
// complete is reused; one with a checkpoint resumes; any other is run again from scratch.
// Over MPI the pending runs are handed out by expected cost, longest first; the study
// directory is the only shared state.
#pragma once

#include "study_matrix.h"

#include "../../common/command.h"

#include <mpi.h>

#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace pscreep
{
  enum class RunState { fresh, stale, resumable, complete };
  enum class RunStatus { none = 0, cached = 1, computed = 2, resumed = 3, failed = 4 };
  std::string to_string(RunStatus s);

  struct PlannedRun
  {
    std::string name, directory;
    const Command *command = nullptr;
    std::unique_ptr<dealii::ParameterHandler> prm;
    std::string settings;     // parameters.prm without its comment lines
    bool is_pack = false;     // the pack preparation (`pscreep aggregate`, Task = prepare)
    bool needs_pack = false;  // a 3-D creep run (reads the prepared pack)
    double cost = 0.;
    StudyRun run;             // the conditions (not for the pack)
  };

  struct StudyRecord
  {
    RunStatus status = RunStatus::none;
    double seconds = 0.;
    int rank = -1;
  };

  class StudyPlanner
  {
  public:
    /// The commands whose parameters a study file holds (their sections are declared at the
    /// top level of the study file, shared sections such as Rate law and Material once).
    StudyPlanner();
    void declare_parameters(dealii::ParameterHandler &prm) const;

    /// The pack preparation (if any run is 3-D) followed by every run of the matrix, each
    /// validated by its command (InputError before anything is written). Throws InputError if
    /// the study file sets an entry the matrix sets.
    std::vector<PlannedRun> plan(dealii::ParameterHandler &study_prm, const std::string &study_directory) const;

  private:
    std::unique_ptr<Command> aggregate_, chain_;
  };

  /// Surveys every run's directory, hands the pending runs out over the ranks of `comm`
  /// (longest first, the pack on rank 0 first), runs them (a failed run is reported by name
  /// in one line and does not stop the others) and gathers every run's record on every rank.
  std::vector<StudyRecord> run_study(const std::vector<PlannedRun> &runs, MPI_Comm comm, std::ostream &log);
}  // namespace pscreep
