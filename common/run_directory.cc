#include "run_directory.h"

#include "hdf5_checksum.h"
#include "input_error.h"
#include "run_journal.h"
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
    bool is_output_kind(const fs::path &name)
    {
      const std::string ext = name.extension().string();
      for (const char *k : {".prm", ".json", ".h5", ".vtp", ".vtu", ".pvd", ".html", ".md", ".csv", ".png", ".txt"})
        if (ext == k) return true;
      return false;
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
        run_journal::open(directory_, false, false, false);
        return;
      }
    // Temporary files of a killed run are incomplete by definition: <name>.tmp beside a kind of
    // file pscreep writes (a user's notes.tmp stays).
    for (const auto &e : fs::directory_iterator(directory_, ec))
      if (e.is_regular_file() && e.path().extension() == ".tmp" && is_output_kind(e.path().stem()))
        fs::remove(e.path(), ec);
    for (const auto &e : fs::directory_iterator(directory_, ec))
      if (run_journal::is_journal(e.path())) run_journal::settle_killed_run(directory_, e.path());
    const std::optional<RunManifest> earlier = read_manifest(directory_);
    run_journal::open(directory_, created, created_lock, earlier && earlier->state == "finished");
    if (!claim) return;
    try
      {
        run_journal::claim(directory_, command, *claim);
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
