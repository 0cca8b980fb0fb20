// The `pscreep <command> <input.prm> [--set "Section/Name=value"]... [--output DIR]` driver.
// A command declares its parameters, reads and validates them (throwing InputError before
// it touches the output directory), then runs.
#pragma once

#include "run_directory.h"

#include <deal.II/base/parameter_handler.h>

#include <memory>
#include <string>
#include <vector>

namespace pscreep
{
  struct CommandOptions
  {
    std::string input_file;                 // may be empty: all defaults
    std::vector<std::string> overrides;     // "--set" values, in order
    std::string output_directory;           // --output (default: output-<input name>)
    std::string resume_directory;           // --resume DIR (commands that support it)
    std::string run_directory;              // the directory argument of commands that take one
    std::vector<std::string> resume_notes;  // "# Resumed ..." lines for parameters.prm (--resume)
    bool check_only = false;                // validate the inputs, return 0 before touching any directory
    bool skip_damaged = false;              // --skip-damaged (commands that read earlier runs)
    bool overwrite = false;                 // --overwrite: replace another run in the output directory
    std::vector<std::string> caller_files;  // written into the output directory by the caller (a study's run.log)
  };

  /// The claim of a run on its output directory (common/run_directory.h): the ShortJSON tree of
  /// `prm`, --resume and --overwrite; `kept`: the command's caches (and the caller's files).
  RunClaim run_claim(const dealii::ParameterHandler &prm, const CommandOptions &options,
                     const std::vector<std::string> &kept = {});

  class Command
  {
  public:
    virtual ~Command() = default;
    virtual std::string name() const = 0;
    virtual std::string summary() const = 0;
    /// Declares the command's parameters in `prm`, each bound to a member of this object
    /// (common/parameters.h), so one command object serves one parameter set: `prm` fills
    /// the members as it reads the input file and the --set overrides.
    virtual void declare_parameters(dealii::ParameterHandler &prm) = 0;
    /// Validates the parameters read into the members (`prm`: the same, already filled, for
    /// parameters.prm), runs, writes outputs. Returns the process exit status.
    virtual int run(dealii::ParameterHandler &prm, const CommandOptions &options) = 0;
    virtual bool supports_resume() const { return false; }
    /// Whether the command reads earlier runs and takes --skip-damaged (leave out, and list,
    /// the damaged ones instead of stopping at the first).
    virtual bool can_skip_damaged() const { return false; }
    /// The entries ("Section/Name") a --resume may change: later stops, a longer final time,
    /// more steps. Every other parameter is the checkpoint's (common/resume.h).
    virtual std::vector<std::string> resume_continuations() const { return {}; }
    /// Under mpirun with more than one rank, only commands that return true here may run.
    virtual bool runs_in_parallel() const { return false; }
    /// Whether the command starts MPI on one rank without a launcher (it distributes work
    /// itself); false for a command that only uses the ranks a launcher gave it.
    virtual bool starts_mpi() const { return runs_in_parallel(); }
    /// The positional argument is an earlier run's directory (its parameters.prm is read, and
    /// the output goes to DIR/<command> unless --output says otherwise).
    virtual bool takes_run_directory() const { return false; }
    /// With takes_run_directory(): whether DIR/parameters.prm is this command's input (false:
    /// the command's own parameters are the defaults plus --set overrides).
    virtual bool reads_run_parameters() const { return true; }
  };

  /// True if the process was started by an MPI launcher (mpirun, mpiexec, srun with PMI) or if
  /// argv names a command that runs in parallel: only then does main start MPI.
  bool needs_mpi(int argc, char **argv, const std::vector<std::unique_ptr<Command>> &commands);

  /// Parses argv, dispatches to a command, turns errors into one "pscreep: error: ..." line
  /// and a non-zero exit status.
  int pscreep_main(int argc, char **argv, const std::vector<std::unique_ptr<Command>> &commands);
}  // namespace pscreep
