// The output contract every command follows: one run = one directory holding
//   parameters.prm  (all parameters actually used),
//   summary.json    (key results; each command documents its keys),
//   results.h5      (time series under /time_series/<name>, each dataset with `units`).
// Every file is written to a temporary name and renamed, so a crash never leaves a truncated
// file in place of a good one.
#pragma once

#include "hdf5_file.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace pscreep
{
  /// Writes `content` to `path` through `path.tmp` and an atomic rename.
  void atomic_write_text(const std::string &path, const std::string &content);

  /// `git describe` of the source tree at configure time.
  std::string code_version();
  /// Current UTC time, ISO 8601.
  std::string utc_timestamp();

  /// The parameter file text a run saves (parameters.prm and the `parameters` attribute).
  std::string parameters_text(const dealii::ParameterHandler &prm, const std::string &command);

  /// Throws ConvergenceError naming the first NaN or infinite number in a summary.
  void require_finite_results(const nlohmann::json &summary, const std::string &path);

  /// Bad input found after a run opened its directory: put back every file it replaced or
  /// added (the run directories keep an undo journal of hard links until the run ends).
  void undo_run_directory_changes();
  /// How a run's use of its directories ends.
  enum class RunEnd
  {
    running,   // not yet: what is written so far stays (the runs of a study open their own)
    finished,  // successfully
    failed     // a solver failure, a full disk, ...: a finished run that was there is put back;
               // in a directory without one the files stay (a checkpoint to resume from)
  };
  /// Ends the journals, and writes each claimed directory's manifest with the state `end`.
  void keep_run_directory_changes(RunEnd end = RunEnd::finished);

  /// What a new run claims of its output directory (common/run_manifest.h): a directory that
  /// holds another run (other command, other parameters) or files no manifest names is refused
  /// with InputError unless `overwrite`; then, or if it holds the same run, the earlier run's
  /// files are removed (put back if the new run does not finish). `kept` entries (files,
  /// "dir/" for a folder or nested run) are the command's caches, kept and reused.
  struct RunClaim
  {
    nlohmann::json parameters;  // the ShortJSON tree of the run's parameters; null: none
    bool resume = false;        // --resume: the directory's files are the run's own
    bool overwrite = false;     // --overwrite
    std::vector<std::string> kept;
  };

  class RunDirectory;
  /// The run directory of a command whose ranks of MPI_COMM_WORLD run together: opened by rank
  /// 0 alone (the others get none). If it cannot be opened (another run holds its lock, it is
  /// not writable) every rank throws InputError, so that no rank goes on alone.
  std::unique_ptr<RunDirectory> open_on_rank_zero(const std::string &directory, const std::string &command,
                                                  const std::optional<RunClaim> &claim = std::nullopt);

  /// One run's output directory, locked for this process (a second process that opens it fails
  /// at once with InputError: flock on DIR/.pscreep-lock).
  class RunDirectory
  {
  public:
    /// Creates the directory if needed (throws InputError if it cannot be created or written).
    /// With a `claim`, checks and takes the directory for a new run (RunClaim); without, it is
    /// a directory this process holds already, or one outside the run contract (tests).
    RunDirectory(const std::string &directory, const std::string &command,
                 const std::optional<RunClaim> &claim = std::nullopt);
    ~RunDirectory();
    RunDirectory(const RunDirectory &) = delete;
    RunDirectory &operator=(const RunDirectory &) = delete;

    const std::string &directory() const { return directory_; }
    std::string file(const std::string &name) const;

    /// parameters.prm (and the `parameters` attribute of results.h5): its header line, then
    /// `notes` (the "# Resumed ..." lines of a resumed run), then every parameter.
    void write_parameters(const dealii::ParameterHandler &prm, const std::vector<std::string> &notes = {}) const;
    /// Adds "command", "code_version" and "finished_utc" to the summary, then writes it.
    void write_summary(nlohmann::json summary) const;
    /// Calls `fill` on a fresh HDF5 file at results.h5.tmp (with provenance attributes on "/")
    /// and renames it to results.h5 once it is complete.
    void write_results(const std::function<void(HDF5File &)> &fill, const std::string &name = "results.h5") const;

  private:
    std::string directory_, command_, parameters_text_;
  };
}  // namespace pscreep
