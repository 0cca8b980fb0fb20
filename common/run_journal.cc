#include "run_journal.h"

#include "hdf5_checksum.h"
#include "input_error.h"
#include "run_manifest.h"
#include "text.h"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace pscreep
{
  namespace fs = std::filesystem;

  namespace
  {
    // The undo journal of the run directories of this process: hard links to every file a
    // directory's tree held when the run opened it, so that a run rejected for bad input
    // (exit status 2), or one that fails where a finished run was, leaves the directory
    // exactly as it found it, whatever was already written.
    struct Journal
    {
      fs::path directory, backup;
      bool created = false;        // the run created the directory
      bool created_lock = false;   // ... or its lock file (removed by an undo, kept otherwise)
      bool held_finished = false;  // the directory held a finished run
      std::vector<std::string> originals, original_directories;  // relative paths
      bool linked = false;                                       // the hard links exist (not on every file system)
    };
    std::vector<Journal> journals;

    // What a checked open claimed its directory for (the manifest the run ends with).
    struct ClaimedRun
    {
      fs::path key;
      RunManifest manifest;
      std::vector<std::string> kept, foreign;  // foreign: entries at open that no manifest named
    };
    std::vector<ClaimedRun> claimed;

    // The journal of process P is DIR/.pscreep-undo-P, marked as pscreep's by the file
    // .pscreep-journal in it: a folder of the user's, whatever its name, is never removed.
    const std::string journal_marker = ".pscreep-journal";
    const std::string finished_mark = "held a finished run";

    bool is_journal_directory(const fs::path &p)
    {
      std::error_code ec;
      return fs::is_directory(p, ec) && p.filename().string().rfind(undo_prefix, 0) == 0 &&
             fs::exists(p / journal_marker, ec);
    }

    fs::path directory_key(const fs::path &directory)
    {
      std::error_code ec;
      return fs::weakly_canonical(directory, ec);
    }

    // Every regular file below `dir` (relative paths), journals left out; and the directories.
    void tree_files(const fs::path &root, const fs::path &dir, std::vector<std::string> &out,
                    std::vector<std::string> *directories = nullptr)
    {
      std::error_code ec;
      for (const auto &e : fs::directory_iterator(dir, ec))
        {
          if (is_journal_directory(e.path()) || e.path().filename() == journal_marker) continue;
          const std::string rel = fs::relative(e.path(), root, ec).generic_string();
          if (e.is_directory(ec) && !e.is_symlink(ec))
            {
              if (directories) directories->push_back(rel);
              tree_files(root, e.path(), out, directories);
            }
          else if (e.is_regular_file(ec)) out.push_back(rel);
        }
    }

    // Removes the empty sub-directories of `dir` that are not among `keep` (deepest first).
    void remove_new_empty_directories(const fs::path &root, const fs::path &dir, const std::vector<std::string> &keep)
    {
      std::error_code ec;
      for (const auto &e : fs::directory_iterator(dir, ec))
        if (e.is_directory(ec) && !e.is_symlink(ec) && !is_journal_directory(e.path()))
          {
            remove_new_empty_directories(root, e.path(), keep);
            const std::string rel = fs::relative(e.path(), root, ec).generic_string();
            if (std::find(keep.begin(), keep.end(), rel) == keep.end() && fs::is_empty(e.path(), ec))
              fs::remove(e.path(), ec);
          }
    }

    void write_marker(const Journal &j)
    {
      std::ofstream(j.backup / journal_marker) << "undo journal of a pscreep run\n"
                                               << (j.held_finished ? finished_mark + "\n" : std::string());
    }

    bool marks_finished_run(const fs::path &backup)
    {
      std::ifstream in(backup / journal_marker);
      std::ostringstream s;
      s << in.rdbuf();
      return s.str().find(finished_mark) != std::string::npos;
    }

    // Puts the directory back as the journal found it: files added since are removed, the
    // originals linked back, sub-directories the run created removed if empty. (pscreep replaces
    // every file through a rename, so the journal's links keep the original content.)
    void restore(const fs::path &directory, const fs::path &backup, const std::vector<std::string> &originals,
                 const std::vector<std::string> &original_directories, bool remove_lock)
    {
      std::error_code ec;
      std::vector<std::string> now;
      tree_files(directory, directory, now);
      for (const std::string &f : now)
        if ((remove_lock || f != lock_name) && std::find(originals.begin(), originals.end(), f) == originals.end())
          fs::remove(directory / f, ec);
      for (const std::string &name : originals)
        if (!fs::exists(directory / name) || !fs::equivalent(directory / name, backup / name, ec))
          {
            fs::create_directories((directory / name).parent_path(), ec);
            fs::rename(backup / name, directory / name, ec);
          }
      remove_new_empty_directories(directory, directory, original_directories);
      fs::remove_all(backup, ec);
    }

    // A journal left by a killed run (the lock is ours now, so its process is gone): a finished
    // run it had started to replace is put back; otherwise the files the killed run created are
    // added to its manifest, so that the next run knows them as that run's.
    void settle(const fs::path &directory, const fs::path &backup)
    {
      std::error_code ec;
      std::vector<std::string> originals, directories;
      tree_files(backup, backup, originals, &directories);
      if (marks_finished_run(backup))
        {
          restore(directory, backup, originals, directories, false);
          return;
        }
      if (auto m = read_manifest(directory))
        {
          for (const std::string &e : directory_entries(directory))
            if (std::find(originals.begin(), originals.end(), e) == originals.end() ||
                !fs::equivalent(directory / e, backup / e, ec))
              m->entries.push_back(e);
          m->state = "interrupted";
          write_manifest(directory, *m);
        }
      fs::remove_all(backup, ec);
    }

    void open_journal(const fs::path &directory, bool created, bool created_lock, bool held_finished)
    {
      Journal j{
        directory, directory / (undo_prefix + std::to_string(::getpid())), created, created_lock, held_finished, {}, {},
        false};
      std::error_code ec;
      fs::create_directory(j.backup, ec);
      if (!ec)
        {
          write_marker(j);
          tree_files(directory, directory, j.originals, &j.original_directories);
          j.linked = true;
          for (const std::string &name : j.originals)
            {
              if (name == lock_name) continue;
              fs::create_directories((j.backup / name).parent_path(), ec);
              if (!ec) fs::create_hard_link(directory / name, j.backup / name, ec);
              if (ec)
                {
                  fs::remove_all(j.backup, ec);
                  j.linked = false;  // no hard links here: no undo
                  break;
                }
            }
          j.originals.erase(std::remove(j.originals.begin(), j.originals.end(), lock_name), j.originals.end());
        }
      journals.push_back(j);
    }

    void undo(const Journal &j)
    {
      std::error_code ec;
      if (j.created)
        {
          fs::remove_all(j.directory, ec);
          return;
        }
      if (j.linked) restore(j.directory, j.backup, j.originals, j.original_directories, j.created_lock);
    }

    bool owned_by(const std::string &entry, const std::vector<std::string> &list)
    {
      for (const std::string &l : list)
        if (entry == l || (!l.empty() && l.back() == '/' && entry.rfind(l, 0) == 0)) return true;
      return false;
    }

    // The manifest a claimed run ends with: every entry now there except the foreign ones it
    // found and left untouched, and the kept caches.
    void update_manifest(const Journal &j, const std::string &state)
    {
      const fs::path key = directory_key(j.directory);
      for (const ClaimedRun &c : claimed)
        if (c.key == key)
          {
            RunManifest m = c.manifest;
            m.state = state;
            m.entries = c.kept;
            std::error_code ec;
            for (const std::string &e : directory_entries(j.directory))
              {
                const bool foreign = std::find(c.foreign.begin(), c.foreign.end(), e) != c.foreign.end();
                const bool replaced = foreign && j.linked && e.back() != '/' && fs::exists(j.backup / e, ec) &&
                                      !fs::equivalent(j.directory / e, j.backup / e, ec);
                if (!foreign || replaced) m.entries.push_back(e);
              }
            write_manifest(j.directory, m);
            return;
          }
    }

    void end_journal(const Journal &j, RunEnd end)
    {
      std::error_code ec;
      if (end == RunEnd::failed && j.held_finished)
        {
          undo(j);
          return;
        }
      try
        {
          update_manifest(j, end == RunEnd::finished ? "finished" : end == RunEnd::failed ? "failed" : "running");
        }
      catch (const std::exception &)  // a full disk: the run's files stay, the manifest is older
        {
        }
      fs::remove_all(j.backup, ec);
    }
  }  // namespace

  void undo_run_directory_changes()
  {
    for (auto j = journals.rbegin(); j != journals.rend(); ++j) undo(*j);
    journals.clear();
  }

  void keep_run_directory_changes(RunEnd end)
  {
    for (const Journal &j : journals) end_journal(j, end);
    journals.clear();
  }

  namespace
  {
    // The checks of a new run in a directory (--resume continues what is there): a directory
    // that holds another run, or files no manifest names, is refused unless --overwrite. Then
    // the earlier run's files go, but for the caches the command keeps.
    ClaimedRun check_claim(const fs::path &dir, const std::string &command, const RunClaim &claim)
    {
      ClaimedRun c;
      c.key = directory_key(dir);
      c.manifest.command = command;
      c.manifest.parameters = claim.parameters;
      c.manifest.parameters_key = fnv1a_hex(claim.parameters.dump());
      c.kept = claim.kept;
      if (claim.resume) return c;
      const std::optional<RunManifest> m = read_manifest(dir);
      std::vector<std::string> unknown;
      for (const std::string &e : directory_entries(dir))
        if (!(m && owned_by(e, m->entries)) && !owned_by(e, claim.kept)) unknown.push_back(e);
      std::string what;
      const std::string earlier = m ? "a" + std::string(m->state == "interrupted" ? "n " : " ") + m->state +
                                        " run of 'pscreep " + m->command + "'"
                                    : std::string();
      if (m && m->command != command) what = earlier;
      else if (m && m->parameters_key != c.manifest.parameters_key)
        what = earlier + " with other parameters (" + first_difference(m->parameters, claim.parameters) + ")";
      if (!unknown.empty())
        what += (what.empty() ? "" : ", and ") + std::to_string(unknown.size()) +
                " file(s) no pscreep manifest names (" + list_some(unknown) + ")";
      if (!what.empty() && !claim.overwrite)
        throw InputError("the output directory '" + dir.string() + "' holds " + what +
                         ": choose another --output, or give --overwrite to replace " +
                         (m ? "that run (only the files its manifest names are removed)"
                            : "them (nothing is removed; the run writes over its own file names)"));
      if (m)
        {
          std::vector<std::string> earlier_files;
          for (const std::string &e : m->entries)
            if (!owned_by(e, claim.kept)) earlier_files.push_back(e);
          remove_entries(dir, earlier_files);
        }
      c.foreign = unknown;
      return c;
    }
  }  // namespace

  bool run_journal::is_journal(const fs::path &p) { return is_journal_directory(p); }

  void run_journal::settle_killed_run(const fs::path &directory, const fs::path &backup) { settle(directory, backup); }

  void run_journal::open(const fs::path &directory, bool created, bool created_lock, bool held_finished)
  {
    open_journal(directory, created, created_lock, held_finished);
  }

  void run_journal::claim(const fs::path &directory, const std::string &command, const RunClaim &claim)
  {
    ClaimedRun c = check_claim(directory, command, claim);
    claimed.erase(std::remove_if(claimed.begin(), claimed.end(), [&](const ClaimedRun &o) { return o.key == c.key; }),
                  claimed.end());
    claimed.push_back(c);
    update_manifest(journals.back(), "running");
  }
}  // namespace pscreep
