// The undo journal and the claims of the run directories of this process (internal to
// common/run_directory.cc; the rules are in docs/outputs.md): hard links to every file of a
// directory's tree when a run opens it, put back when the run is rejected for bad input or
// fails where a finished run was; and the manifest each claimed directory ends with.
#pragma once

#include "run_directory.h"

#include <filesystem>
#include <string>

namespace pscreep::run_journal
{
  /// Whether `path` is a journal folder (DIR/.pscreep-undo-<pid> holding .pscreep-journal).
  bool is_journal(const std::filesystem::path &path);
  /// A journal left by a killed run (the caller holds the lock): puts back the finished run
  /// it had begun to replace, or lists the killed run's files in its manifest.
  void settle_killed_run(const std::filesystem::path &directory, const std::filesystem::path &journal);
  /// Opens the journal of `directory` (`held_finished`: it holds a finished run).
  void open(const std::filesystem::path &directory, bool created, bool created_lock, bool held_finished);
  /// The checks of RunClaim (InputError) for the journal just opened, then its "running" manifest.
  void claim(const std::filesystem::path &directory, const std::string &command, const RunClaim &claim);
}  // namespace pscreep::run_journal
