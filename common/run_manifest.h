// Which run a directory holds, and which of its files are that run's: DIR/.pscreep-manifest.json
// names the command, the parameters (their ShortJSON tree and its FNV-1a key), the state
// (running, finished, failed) and every entry the run owns, as paths relative to DIR. A
// sub-directory that holds a manifest of its own is another run (a study's runs, an analysis)
// and is one entry, "name/".
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace pscreep
{
  struct RunManifest
  {
    std::string command, parameters_key, state;  // state: running | finished | failed
    nlohmann::json parameters;                   // null: a command without parameters
    std::vector<std::string> entries;            // sorted
  };

  extern const char *const manifest_name;  // ".pscreep-manifest.json"
  extern const char *const lock_name;      // ".pscreep-lock" (common/run_directory.h)
  extern const char *const undo_prefix;    // ".pscreep-undo-": the undo journals (common/run_journal.h)

  /// The manifest of `directory`; nullopt if there is none. A manifest that cannot be read is
  /// nullopt too (its run's files then count as files no manifest names).
  std::optional<RunManifest> read_manifest(const std::filesystem::path &directory);
  /// Writes the manifest (entries sorted) through a temporary file and a rename.
  void write_manifest(const std::filesystem::path &directory, RunManifest manifest);

  /// The entries of `directory`: regular files (relative paths, also in plain sub-directories)
  /// and nested runs ("name/"); pscreep's own lock, manifest and undo journals left out.
  std::vector<std::string> directory_entries(const std::filesystem::path &directory);
  /// Whether `name` (a file name) is one of pscreep's bookkeeping files: lock, manifest, journal.
  bool is_bookkeeping(const std::string &name);

  /// Removes these entries of `directory` (a nested run by its own manifest, recursively),
  /// then the sub-directories this left empty. Files not named are never touched.
  void remove_entries(const std::filesystem::path &directory, const std::vector<std::string> &entries);

  /// "Section/Name = old here new" for the first entry where two parameter trees differ; empty
  /// if they are equal.
  std::string first_difference(const nlohmann::json &earlier, const nlohmann::json &now);
}  // namespace pscreep
