// The plan of a study: every run as a parameter set of an existing command, `pscreep
// aggregate` (3-D creep, or the one pack preparation) or `pscreep chain`, declared by that
// command, copied from the study file and set by the matrix, and validated by the command's
// own checks before anything is written.
#pragma once

#include "study_matrix.h"

#include "../common/command.h"

#include <memory>
#include <string>
#include <vector>

namespace pscreep::study
{
  struct PlannedRun
  {
    std::string name, directory;
    std::unique_ptr<Command> command;  // bound to prm: one command object per run
    std::unique_ptr<dealii::ParameterHandler> prm;
    std::string settings;     // parameters.prm without its comment lines
    bool is_pack = false;     // the pack preparation (`pscreep aggregate`, Task = prepare)
    bool needs_pack = false;  // a 3-D creep run (reads the prepared pack)
    double cost = 0.;
    StudyRun run;  // the conditions (not for the pack)
  };

  class StudyPlanner
  {
  public:
    /// The commands whose parameters a study file holds (their sections are declared at the
    /// top level of the study file, shared sections such as Rate law and Material once).
    StudyPlanner();
    /// Binds the sections of the study file to this planner's commands and matrix.
    void declare_parameters(dealii::ParameterHandler &prm);

    /// The pack preparation (if any run is 3-D) followed by every run of the matrix, each
    /// validated by its command (InputError before anything is written). Throws InputError if
    /// the study file sets an entry the matrix sets.
    std::vector<PlannedRun> plan(dealii::ParameterHandler &study_prm, const std::string &study_directory) const;

  private:
    std::unique_ptr<Command> aggregate_, chain_;
    StudyMatrixParameters matrix_;
  };

  /// A parameters.prm text without its comments and blank lines: what the cache compares.
  std::string saved_settings(const std::string &parameters_text);
}  // namespace pscreep::study
