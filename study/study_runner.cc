#include "study_runner.h"

#include "../common/hdf5_checksum.h"
#include "../common/input_error.h"
#include "../common/run_directory.h"
#include "../common/run_manifest.h"
#include "../common/text.h"
#include "../common/work_distribution.h"

#include <deal.II/base/mpi.h>

#include <fcntl.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace fs = std::filesystem;

namespace pscreep::study
{
  namespace
  {
    /// The state of a planned run's directory; `damage`: what is damaged, if it is.
    RunState survey(const PlannedRun &p, std::string *damage = nullptr)
    {
      const fs::path d(p.directory);
      if (!fs::exists(d / "parameters.prm")) return fs::exists(d) ? RunState::stale : RunState::fresh;
      if (saved_settings(read_text_file((d / "parameters.prm").string())) != p.settings) return RunState::stale;
      bool complete = fs::exists(d / "results.h5") && (!p.is_pack || fs::exists(d / "prepared_pack.h5"));
      try
        {
          const auto s = nlohmann::json::parse(read_text_file((d / "summary.json").string()));
          complete = complete && s.value("command", "") == p.command->name() && s.contains("finished_utc");
        }
      catch (const std::exception &)
        {
          complete = false;
        }
      if (complete)
        {
          try
            {
              verify_hdf5_content_checksum((d / "results.h5").string(), "results.h5");
              if (p.is_pack) verify_hdf5_content_checksum((d / "prepared_pack.h5").string(), "prepared_pack.h5");
            }
          catch (const InputError &e)
            {
              if (damage) *damage = e.what();
              return RunState::damaged;
            }
          return RunState::complete;
        }
      return p.needs_pack && fs::exists(d / "checkpoint.h5") ? RunState::resumable : RunState::stale;
    }

    /// The process's stderr (std::cerr and the progress lines) into the run's run.log while
    /// its command runs.
    class RedirectedErrors
    {
    public:
      explicit RedirectedErrors(const std::string &file)
      {
        std::cerr.flush();
        std::fflush(stderr);
        const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
        if (fd < 0) throw std::runtime_error("cannot write '" + file + "'");
        saved_ = ::dup(2);
        ::dup2(fd, 2);
        ::close(fd);
      }
      ~RedirectedErrors()
      {
        std::cerr.flush();
        std::fflush(stderr);
        ::dup2(saved_, 2);
        ::close(saved_);
      }

    private:
      int saved_ = -1;
    };

    std::string one_line(std::string s)
    {
      std::replace(s.begin(), s.end(), '\n', ' ');
      return s.size() > 300 ? s.substr(0, 300) + "..." : s;
    }

    /// Runs one planned run in its directory; never throws.
    StudyRecord execute(const PlannedRun &p, RunState state, int rank, std::ostream &log, const std::string &who,
                        bool overwrite)
    {
      StudyRecord rec;
      rec.rank = rank;
      const auto t0 = std::chrono::steady_clock::now();
      const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
      std::string error;
      try
        {
          fs::create_directories(p.directory);
          log << who +
                   (state == RunState::resumable ? "resumed "
                    : state == RunState::damaged ? "started again (damaged) "
                                                 : "started ") +
                   p.name + "\n"
              << std::flush;
          CommandOptions o;
          o.output_directory = p.directory;
          if (state == RunState::resumable) o.resume_directory = p.directory;
          // A damaged run is this run's own to replace; one of other settings only with --overwrite
          // (require_no_replaced_runs).
          o.overwrite = state == RunState::damaged || (state == RunState::stale && overwrite);
          o.caller_files = {"run.log"};
          RedirectedErrors redirect((fs::path(p.directory) / "run.log").string());
          try
            {
              if (p.command->run(*p.prm, o) != 0) error = "the command returned a non-zero status";
              keep_run_directory_changes(error.empty() ? RunEnd::finished : RunEnd::failed);
            }
          catch (const InputError &e)
            {
              undo_run_directory_changes();
              error = std::string("bad input: ") + e.what();
            }
          catch (const ConvergenceError &e)
            {
              keep_run_directory_changes(RunEnd::failed);
              error = std::string("solver did not converge: ") + e.what();
            }
          catch (const std::exception &e)
            {
              keep_run_directory_changes(RunEnd::failed);
              error = e.what();
            }
          if (!error.empty()) std::cerr << "pscreep study: run failed: " << one_line(error) << "\n";
        }
      catch (const std::exception &e)
        {
          error = e.what();
        }
      rec.seconds = elapsed();
      rec.status = !error.empty()                 ? RunStatus::failed
                   : state == RunState::resumable ? RunStatus::resumed
                                                  : RunStatus::computed;
      std::ostringstream line;
      line << who << (error.empty() ? "finished " : "FAILED ") << p.name << " in " << std::setprecision(3)
           << rec.seconds << " s";
      if (!error.empty()) line << ": " << one_line(error) << " (log: " << p.directory << "/run.log)";
      line << '\n';
      log << line.str() << std::flush;  // one piece: the ranks share stderr
      return rec;
    }
  }  // namespace

  std::string to_string(RunStatus s)
  {
    switch (s)
      {
        case RunStatus::cached: return "cached";
        case RunStatus::computed: return "computed";
        case RunStatus::resumed: return "resumed";
        case RunStatus::failed: return "failed";
        default: return "not run";
      }
  }

  namespace
  {
    RunState survey_or_stale(const PlannedRun &p)
    {
      try
        {
          return survey(p);
        }
      catch (const std::exception &)  // an unreadable directory: run it again
        {
          return RunState::stale;
        }
    }

    std::vector<RunState> survey_all(const std::vector<PlannedRun> &runs)
    {
      std::vector<RunState> states;
      for (const PlannedRun &p : runs) states.push_back(survey_or_stale(p));
      return states;
    }

    /// This rank's share of the work: the complete runs are cached (reported by rank 0), the
    /// pack preparation (run 0, if pending) is rank 0's, the others are balanced over the ranks
    /// by expected cost, those that do not need the pack first (no rank idles while rank 0
    /// prepares it).
    struct RankWork
    {
      std::vector<StudyRecord> records;
      bool pack_pending = false;
      std::vector<unsigned int> order;
    };

    RankWork assign_runs(const std::vector<PlannedRun> &runs, const std::vector<RunState> &states, int rank, int size,
                         std::ostream &log, const std::string &who)
    {
      RankWork w;
      w.records.resize(runs.size());
      std::vector<unsigned int> pending;
      std::vector<double> costs;
      for (unsigned int i = 0; i < runs.size(); ++i)
        if (states[i] == RunState::complete)
          {
            w.records[i] = {RunStatus::cached, 0., -1};
            if (rank == 0) log << who + "cached " + runs[i].name + "\n" << std::flush;
          }
        else if (runs[i].is_pack) w.pack_pending = true;
        else pending.push_back(i), costs.push_back(runs[i].cost);
      std::vector<double> initial(size, 0.);
      if (w.pack_pending) initial[0] = runs[0].cost;
      const auto plan = longest_first_assignment(costs, size, initial);
      for (unsigned int k : plan[rank]) w.order.push_back(pending[k]);
      std::stable_partition(w.order.begin(), w.order.end(), [&](unsigned int i) { return !runs[i].needs_pack; });
      return w;
    }

    /// Runs this rank's share; a run that needs the pack waits for rank 0 to have written it.
    void execute_assigned(const std::vector<PlannedRun> &runs, const std::vector<RunState> &states, RankWork &w,
                          MPI_Comm comm, int rank, std::ostream &log, const std::string &who, bool overwrite)
    {
      MPI_Request pack_ready = MPI_REQUEST_NULL;
      bool pack_ok = true;
      if (w.pack_pending && rank == 0)
        {
          w.records[0] = execute(runs[0], states[0], rank, log, who, overwrite);
          pack_ok = w.records[0].status != RunStatus::failed;
        }
      if (w.pack_pending) MPI_Ibarrier(comm, &pack_ready);  // rank 0 posts it once the pack is written
      bool waited = !w.pack_pending || rank == 0;
      for (unsigned int i : w.order)
        {
          if (runs[i].needs_pack && !waited)
            {
              MPI_Wait(&pack_ready, MPI_STATUS_IGNORE);
              waited = true;
              pack_ok = survey(runs[0]) == RunState::complete;
            }
          if (runs[i].needs_pack && !pack_ok)
            {
              w.records[i] = {RunStatus::failed, 0., rank};
              log << who + "FAILED " + runs[i].name + ": the pack preparation failed (log: " + runs[0].directory +
                       "/run.log)\n"
                  << std::flush;
              continue;
            }
          w.records[i] = execute(runs[i], states[i], rank, log, who, overwrite);
        }
      if (pack_ready != MPI_REQUEST_NULL) MPI_Wait(&pack_ready, MPI_STATUS_IGNORE);
    }

    /// Every rank learns every record (each run has one owner; the others hold zeros).
    std::vector<StudyRecord> gather_records(const std::vector<StudyRecord> &mine, MPI_Comm comm)
    {
      std::vector<int> status(mine.size()), owner(mine.size());
      std::vector<double> seconds(mine.size());
      for (std::size_t i = 0; i < mine.size(); ++i)
        status[i] = static_cast<int>(mine[i].status), owner[i] = mine[i].rank, seconds[i] = mine[i].seconds;
      MPI_Allreduce(MPI_IN_PLACE, status.data(), status.size(), MPI_INT, MPI_MAX, comm);
      MPI_Allreduce(MPI_IN_PLACE, owner.data(), owner.size(), MPI_INT, MPI_MAX, comm);
      MPI_Allreduce(MPI_IN_PLACE, seconds.data(), seconds.size(), MPI_DOUBLE, MPI_SUM, comm);
      std::vector<StudyRecord> all(mine.size());
      for (std::size_t i = 0; i < mine.size(); ++i) all[i] = {static_cast<RunStatus>(status[i]), seconds[i], owner[i]};
      return all;
    }
  }  // namespace

  void require_intact_pack(const std::vector<PlannedRun> &runs)
  {
    // The runs that used a damaged pack cannot be told from those a new one would give.
    for (const PlannedRun &p : runs)
      {
        std::string damage;
        if (p.is_pack && survey(p, &damage) == RunState::damaged)
          throw InputError("the study's prepared pack in '" + p.directory + "' is damaged (" + damage +
                           "), and its creep runs depend on it: remove '" + p.directory +
                           "' and the 3-D runs to prepare it again; no run was touched");
      }
  }

  void require_no_replaced_runs(const std::vector<PlannedRun> &runs, bool overwrite)
  {
    if (overwrite) return;
    std::vector<std::string> replaced;
    for (const PlannedRun &p : runs)
      {
        std::error_code ec;
        if (fs::exists(p.directory, ec) && !directory_entries(p.directory).empty() &&
            survey_or_stale(p) == RunState::stale)
          replaced.push_back(p.name);
      }
    if (replaced.empty()) return;
    throw InputError(std::to_string(replaced.size()) + " planned run(s) hold a run made with other settings (" +
                     list_some(replaced) +
                     "): give --overwrite to replace them, or choose another --output; no run was touched");
  }

  std::vector<StudyRecord> run_study(const std::vector<PlannedRun> &runs, MPI_Comm comm, std::ostream &log,
                                     bool overwrite)
  {
    const int rank = dealii::Utilities::MPI::this_mpi_process(comm);
    const int size = dealii::Utilities::MPI::n_mpi_processes(comm);
    const std::string who =
      "pscreep study" + (size > 1 ? " [rank " + std::to_string(rank) + "]" : std::string()) + ": ";
    const std::vector<RunState> states = survey_all(runs);
    MPI_Barrier(comm);  // every rank has seen the directories as they were before any run
    RankWork work = assign_runs(runs, states, rank, size, log, who);
    execute_assigned(runs, states, work, comm, rank, log, who, overwrite);
    return gather_records(work.records, comm);
  }
}  // namespace pscreep::study
