#include "run_directory.h"

#include "hdf5_checksum.h"
#include "input_error.h"
#include "run_manifest.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace pscreep
{
  namespace fs = std::filesystem;

  namespace
  {
    // The run directories this process holds the lock of: path, descriptor, RunDirectory
    // objects using it (a second one of the same directory in the process shares the lock;
    // the last one to go releases it).
    struct HeldLock
    {
      fs::path directory;
      int fd;
      int users;
    };
    std::vector<HeldLock> held_locks;
    const char *const lock_name = ".pscreep-lock";

    /// Takes the directory's lock (InputError if another process holds it); true if this
    /// created the lock file.
    bool lock_directory(const std::string &directory, bool &reopened)
    {
      std::error_code ec;
      const fs::path key = fs::weakly_canonical(directory, ec);
      reopened = false;
      for (HeldLock &held : held_locks)
        if (held.directory == key)
          {
            ++held.users;
            reopened = true;
            return false;
          }
      const std::string path = (fs::path(directory) / lock_name).string();
      const bool created = !fs::exists(path, ec);
      const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
      if (fd < 0) throw InputError("cannot create the lock file '" + path + "'");
      if (::flock(fd, LOCK_EX | LOCK_NB) != 0)
        {
          ::close(fd);
          throw InputError("another pscreep run is writing into '" + directory + "' (it holds " + path +
                           "): wait for it to end, or choose another --output");
        }
      held_locks.push_back({key, fd, 1});
      return created;
    }

    void unlock_directory(const std::string &directory)
    {
      std::error_code ec;
      const fs::path key = fs::weakly_canonical(directory, ec);
      for (auto it = held_locks.begin(); it != held_locks.end(); ++it)
        if (it->directory == key && --it->users == 0)
          {
            ::close(it->fd);  // releases the flock
            held_locks.erase(it);
            return;
          }
    }
  }  // namespace

  void atomic_write_text(const std::string &path, const std::string &content)
  {
    const std::string tmp = path + ".tmp";
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw std::runtime_error("cannot write '" + tmp + "'");
      out << content;
      out.flush();
      if (!out) throw std::runtime_error("error while writing '" + tmp + "' (disk full, or a file-size limit?)");
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
  }

  std::string built_version();  // generated at build time (common/write_version.cmake)

  std::string code_version() { return built_version(); }

  void require_finite_results(const nlohmann::json &summary, const std::string &path)
  {
    if (summary.is_number_float() && !std::isfinite(summary.get<double>()))
      throw ConvergenceError("result '" + path + "' is " + (std::isnan(summary.get<double>()) ? "NaN" : "infinite") +
                             ": the run left the range where the model is defined; check the inputs");
    if (summary.is_object())
      for (auto it = summary.begin(); it != summary.end(); ++it)
        require_finite_results(it.value(), path.empty() ? it.key() : path + "/" + it.key());
    if (summary.is_array())
      for (std::size_t k = 0; k < summary.size(); ++k)
        require_finite_results(summary[k], path + "[" + std::to_string(k) + "]");
  }

  std::string utc_timestamp()
  {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    return buf;
  }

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
    const std::string undo_prefix = ".pscreep-undo-", journal_marker = ".pscreep-journal";
    const std::string finished_mark = "held a finished run";

    bool is_journal(const fs::path &p)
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
          if (is_journal(e.path()) || e.path().filename() == journal_marker) continue;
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
        if (e.is_directory(ec) && !e.is_symlink(ec) && !is_journal(e.path()))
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
    void settle_killed_run(const fs::path &directory, const fs::path &backup)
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
    bool is_output_kind(const fs::path &name)
    {
      const std::string ext = name.extension().string();
      for (const char *k : {".prm", ".json", ".h5", ".vtp", ".vtu", ".pvd", ".html", ".md", ".csv", ".png", ".txt"})
        if (ext == k) return true;
      return false;
    }

    std::string list_some(const std::vector<std::string> &names)
    {
      std::string out;
      for (std::size_t i = 0; i < names.size() && i < 3; ++i) out += (i ? ", '" : "'") + names[i] + "'";
      return names.size() > 3 ? out + ", ..." : out;
    }

    // The checks of a new run in a directory (--resume continues what is there): a directory
    // that holds another run, or files no manifest names, is refused unless --overwrite. Then
    // the earlier run's files go, but for the caches the command keeps.
    ClaimedRun claim_directory(const fs::path &dir, const std::string &command, const RunClaim &claim)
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

  std::string parameters_text(const dealii::ParameterHandler &prm, const std::string &command)
  {
    std::ostringstream s;
    s << "# Parameters of pscreep " << command << ", " << code_version() << ", " << utc_timestamp() << "\n";
    prm.print_parameters(s, dealii::ParameterHandler::OutputStyle::PRM);
    return s.str();
  }

  RunDirectory::RunDirectory(const std::string &directory, const std::string &command,
                             const std::optional<RunClaim> &claim)
      : directory_(directory), command_(command)
  {
    std::error_code ec;
    if (directory_.empty()) throw InputError("the output directory name is empty");
    const bool created = !fs::exists(directory_, ec);
    fs::create_directories(directory_, ec);
    if (ec || !fs::is_directory(directory_))
      throw InputError("cannot create output directory '" + directory_ + "'" +
                       (ec ? ": " + ec.message() : std::string()));
    const std::string probe = file(".write_test");
    {
      std::ofstream out(probe);
      if (!out) throw InputError("output directory '" + directory_ + "' is not writable");
    }
    fs::remove(probe, ec);
    bool reopened = false;
    const bool created_lock = lock_directory(directory_, reopened);
    if (reopened)  // this process holds the directory already (its claim stands)
      {
        open_journal(directory_, false, false, false);
        return;
      }
    // Temporary files of a killed run are incomplete by definition: <name>.tmp beside a kind of
    // file pscreep writes (a user's notes.tmp stays).
    for (const auto &e : fs::directory_iterator(directory_, ec))
      if (e.is_regular_file() && e.path().extension() == ".tmp" && is_output_kind(e.path().stem()))
        fs::remove(e.path(), ec);
    for (const auto &e : fs::directory_iterator(directory_, ec))
      if (is_journal(e.path())) settle_killed_run(directory_, e.path());
    const std::optional<RunManifest> earlier = read_manifest(directory_);
    open_journal(directory_, created, created_lock, earlier && earlier->state == "finished");
    if (!claim) return;
    try
      {
        ClaimedRun c = claim_directory(directory_, command, *claim);
        claimed.erase(
          std::remove_if(claimed.begin(), claimed.end(), [&](const ClaimedRun &o) { return o.key == c.key; }),
          claimed.end());
        claimed.push_back(c);
        update_manifest(journals.back(), "running");
      }
    catch (...)
      {
        unlock_directory(directory_);
        throw;
      }
  }

  std::unique_ptr<RunDirectory> open_on_rank_zero(const std::string &directory, const std::string &command,
                                                  const std::optional<RunClaim> &claim)
  {
    const bool parallel = dealii::Utilities::MPI::job_supports_mpi();
    const bool root = !parallel || dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
    std::unique_ptr<RunDirectory> out;
    std::string error;
    if (root)
      {
        try
          {
            out = std::make_unique<RunDirectory>(directory, command, claim);
          }
        catch (const InputError &e)
          {
            error = e.what();
          }
      }
    int failed = error.empty() ? 0 : 1;
    if (parallel) MPI_Bcast(&failed, 1, MPI_INT, 0, MPI_COMM_WORLD);
    if (failed)
      throw InputError(root ? error : "the output directory '" + directory + "' could not be opened on rank 0");
    return out;
  }

  RunDirectory::~RunDirectory() { unlock_directory(directory_); }

  std::string RunDirectory::file(const std::string &name) const { return (fs::path(directory_) / name).string(); }

  void RunDirectory::write_parameters(const dealii::ParameterHandler &prm, const std::vector<std::string> &notes) const
  {
    std::string text = parameters_text(prm, command_), lines;
    for (const std::string &n : notes) lines += n + "\n";
    text.insert(text.find('\n') + 1, lines);
    const_cast<RunDirectory *>(this)->parameters_text_ = text;
    atomic_write_text(file("parameters.prm"), text);
  }

  void RunDirectory::write_summary(nlohmann::json summary) const
  {
    require_finite_results(summary, "");
    summary["command"] = command_;
    summary["code_version"] = code_version();
    summary["finished_utc"] = utc_timestamp();
    atomic_write_text(file("summary.json"), summary.dump(2) + "\n");
  }

  void RunDirectory::write_results(const std::function<void(HDF5File &)> &fill, const std::string &name) const
  {
    const std::string path = file(name), tmp = path + ".tmp";
    {
      HDF5File h5(tmp, HDF5File::Mode::create);
      h5.write_attribute("/", "code_version", code_version());
      h5.write_attribute("/", "command", command_);
      h5.write_attribute("/", "created_utc", utc_timestamp());
      if (!parameters_text_.empty()) h5.write_attribute("/", "parameters", parameters_text_);
      fill(h5);
    }
    try
      {
        add_hdf5_content_checksum(tmp);
      }
    catch (const std::exception &e)  // HDF5 reports failed writes only when the file is read back
      {
        throw std::runtime_error("could not write '" + path +
                                 "' completely (disk full, or a file-size limit?): " + e.what());
      }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
  }
}  // namespace pscreep
