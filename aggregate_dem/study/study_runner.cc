#include "study_runner.h"

#include "../aggregate_command.h"
#include "../chain_command.h"

#include "../../common/input_error.h"
#include "../../common/run_directory.h"
#include "../../common/work_distribution.h"

#include <deal.II/base/mpi.h>

#include <fcntl.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace fs = std::filesystem;

namespace pscreep
{
  namespace
  {
    using dealii::ParameterHandler;

    /// Entries the matrix sets in every run: the study file must leave them alone.
    const std::vector<std::pair<std::string, std::string>> matrix_entries = {
      {"Aggregate/Task", "the study"}, {"Pack/Prepared pack file", "the study (its pack/ run)"},
      {"Pack/Grain size scaling", "Study/Mean radii"}, {"Creep/Temperature", "Study/Temperatures"},
      {"Creep/Confining pressure", "Study/Pressures"}, {"Creep/Film retardation f_r", "Study/Film retardations"},
      {"Compaction/Pressures", "Study/Pressures"}, {"Conditions/Temperature", "Study/Temperatures"},
      {"Conditions/Pressure", "Study/Pressures"}, {"Conditions/Film retardation f_r", "Study/Film retardations"},
      {"Chain/Loading mode", "Study/Geometries"}};

    std::vector<std::string> split_path(const std::string &path)
    {
      std::vector<std::string> parts;
      std::istringstream in(path);
      for (std::string p; std::getline(in, p, '/');) parts.push_back(p);
      return parts;
    }

    std::string get(ParameterHandler &prm, const std::string &path)
    {
      const auto parts = split_path(path);
      for (std::size_t i = 0; i + 1 < parts.size(); ++i) prm.enter_subsection(parts[i]);
      const std::string v = prm.get(parts.back());
      for (std::size_t i = 0; i + 1 < parts.size(); ++i) prm.leave_subsection();
      return v;
    }

    void set(ParameterHandler &prm, const std::string &path, const std::string &value)
    {
      const auto parts = split_path(path);
      for (std::size_t i = 0; i + 1 < parts.size(); ++i) prm.enter_subsection(parts[i]);
      prm.set(parts.back(), value);
      for (std::size_t i = 0; i + 1 < parts.size(); ++i) prm.leave_subsection();
    }

    std::string exact(double x)
    {
      std::ostringstream s;
      s << std::setprecision(17) << x;
      return s.str();
    }

    /// Every entry `to` declares gets the value `from` holds (from declares them all).
    void copy_entries(ParameterHandler &from, ParameterHandler &to)
    {
      std::ostringstream json;
      to.print_parameters(json, ParameterHandler::OutputStyle::ShortJSON);
      std::function<void(const nlohmann::json &, const std::string &)> walk = [&](const nlohmann::json &n,
                                                                                 const std::string &path) {
        for (auto it = n.begin(); it != n.end(); ++it)
          {
            const std::string name = path.empty() ? it.key() : path + "/" + it.key();
            if (it.value().is_object()) walk(it.value(), name);
            else set(to, name, get(from, name));
          }
      };
      walk(nlohmann::json::parse(json.str()), "");
    }

    /// parameters.prm without its comments (code version, time stamp, "# default: ..."
    /// after a changed value, which the saved testing aids keep) and blank lines.
    std::string settings_of(const std::string &text)
    {
      std::istringstream in(text);
      std::string out;
      for (std::string line; std::getline(in, line);)
        {
          line = line.substr(0, line.find('#'));
          line.erase(line.find_last_not_of(" \t\r") + 1);
          if (!line.empty()) out += line + "\n";
        }
      return out;
    }

    std::string read_text(const fs::path &p)
    {
      std::ifstream in(p, std::ios::binary);
      std::ostringstream s;
      s << in.rdbuf();
      return s.str();
    }

    /// Expected CPU seconds of a run on one core (docs/study.md, "Cost model"): a 3-D run
    /// 0.01 s n^1.2 (f_r >= 0.1; twice that below), the preparation 0.003 s n^1.2, a chain
    /// 0.001 s per grain (twice that below f_r = 0.1). Only the ratios matter.
    double expected_cost(const StudyRun &r, double n_spheres, double n_grains)
    {
      const double slow = r.retardation >= 0.1 ? 1. : 2.;
      return slow * (r.is_3d() ? 0.01 * std::pow(n_spheres, 1.2) : 1e-3 * n_grains);
    }
    double preparation_cost(double n_spheres) { return 0.003 * std::pow(n_spheres, 1.2); }

    RunState survey(const PlannedRun &p)
    {
      const fs::path d(p.directory);
      if (!fs::exists(d / "parameters.prm")) return fs::exists(d) ? RunState::stale : RunState::fresh;
      if (settings_of(read_text(d / "parameters.prm")) != p.settings) return RunState::stale;
      bool complete = fs::exists(d / "results.h5") && (!p.is_pack || fs::exists(d / "prepared_pack.h5"));
      try
        {
          const auto s = nlohmann::json::parse(read_text(d / "summary.json"));
          complete = complete && s.value("command", "") == p.command->name() && s.contains("finished_utc");
        }
      catch (const std::exception &)
        {
          complete = false;
        }
      if (complete) return RunState::complete;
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
    StudyRecord execute(const PlannedRun &p, RunState state, int rank, std::ostream &log, const std::string &who)
    {
      StudyRecord rec;
      rec.rank = rank;
      const auto t0 = std::chrono::steady_clock::now();
      const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
      std::string error;
      try
        {
          std::error_code ec;
          if (state == RunState::stale) fs::remove_all(p.directory, ec);
          fs::create_directories(p.directory);
          log << who << (state == RunState::resumable ? "resumed " : "started ") << p.name << std::endl;
          CommandOptions o;
          o.output_directory = p.directory;
          if (state == RunState::resumable) o.resume_directory = p.directory;
          RedirectedErrors redirect((fs::path(p.directory) / "run.log").string());
          try
            {
              if (p.command->run(*p.prm, o) != 0) error = "the command returned a non-zero status";
              keep_run_directory_changes();
            }
          catch (const InputError &e)
            {
              undo_run_directory_changes();
              error = std::string("bad input: ") + e.what();
            }
          catch (const ConvergenceError &e)
            {
              keep_run_directory_changes();
              error = std::string("solver did not converge: ") + e.what();
            }
          catch (const std::exception &e)
            {
              keep_run_directory_changes();
              error = e.what();
            }
          if (!error.empty()) std::cerr << "pscreep study: run failed: " << one_line(error) << "\n";
        }
      catch (const std::exception &e)
        {
          error = e.what();
        }
      rec.seconds = elapsed();
      rec.status = !error.empty() ? RunStatus::failed : state == RunState::resumable ? RunStatus::resumed
                                                                                      : RunStatus::computed;
      std::ostringstream line;
      line << who << (error.empty() ? "finished " : "FAILED ") << p.name << " in " << std::setprecision(3)
           << rec.seconds << " s";
      if (!error.empty()) line << ": " << one_line(error) << " (log: " << p.directory << "/run.log)";
      log << line.str() << std::endl;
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

  StudyPlanner::StudyPlanner() : aggregate_(make_aggregate_command()), chain_(make_chain_command()) {}

  void StudyPlanner::declare_parameters(ParameterHandler &prm) const
  {
    aggregate_->declare_parameters(prm);
    chain_->declare_parameters(prm);
    StudyMatrixSettings::declare_parameters(prm);
  }

  std::vector<PlannedRun> StudyPlanner::plan(ParameterHandler &study, const std::string &study_directory) const
  {
    {
      ParameterHandler defaults;
      declare_parameters(defaults);
      for (const auto &[entry, owner] : matrix_entries)
        if (get(study, entry) != get(defaults, entry))
          throw InputError("'" + entry + "' is set by the study matrix (" + owner +
                           "); remove it from the study file");
    }
    StudyMatrixSettings matrix;
    matrix.parse_parameters(study);
    const double r3d = std::stod(get(study, "Pack/Mean radius")), r1d = std::stod(get(study, "Chain/Grain radius"));
    const double n_spheres = std::stod(get(study, "Pack/Number of spheres"));
    const double n_grains = std::stod(get(study, "Chain/Number of grains"));
    const std::vector<StudyRun> matrix_runs = study_matrix(matrix, r3d, r1d);
    const fs::path dir = fs::absolute(study_directory).lexically_normal();
    const std::string pack_file = (dir / "pack" / "prepared_pack.h5").string();

    auto new_run = [&](const Command &command, const std::string &name) {
      PlannedRun p;
      p.name = name;
      p.directory = (fs::path(study_directory) / name).string();
      p.command = &command;
      p.prm = std::make_unique<ParameterHandler>();
      command.declare_parameters(*p.prm);
      copy_entries(study, *p.prm);
      return p;
    };
    // Validates a run by its command before anything is written (its messages are dropped:
    // they come again in the run's log); a 3-D run is checked on a generated pack.
    auto validate = [&](const PlannedRun &p) {
      std::ostringstream sink;
      std::streambuf *saved = std::cerr.rdbuf(sink.rdbuf());
      CommandOptions o;
      o.check_only = true;
      o.output_directory = p.directory;
      try
        {
          if (p.needs_pack) set(*p.prm, "Pack/Prepared pack file", "");
          p.command->run(*p.prm, o);
          if (p.needs_pack) set(*p.prm, "Pack/Prepared pack file", pack_file);
        }
      catch (const std::exception &e)
        {
          std::cerr.rdbuf(saved);
          throw InputError("run " + p.name + ": " + e.what());
        }
      std::cerr.rdbuf(saved);
    };

    std::vector<PlannedRun> runs;
    std::vector<double> pressures_3d{0.};
    for (const StudyRun &r : matrix_runs)
      if (r.is_3d() && std::find(pressures_3d.begin(), pressures_3d.end(), r.pressure) == pressures_3d.end())
        pressures_3d.push_back(r.pressure);
    std::sort(pressures_3d.begin(), pressures_3d.end());
    if (pressures_3d.size() > 1)
      {
        PlannedRun p = new_run(*aggregate_, "pack");
        p.is_pack = true;
        set(*p.prm, "Aggregate/Task", "prepare");
        std::string list;
        for (double x : pressures_3d) list += (list.empty() ? "" : ", ") + exact(x);
        set(*p.prm, "Compaction/Pressures", list);
        p.cost = preparation_cost(n_spheres);
        runs.push_back(std::move(p));
      }
    for (const StudyRun &r : matrix_runs)
      {
        PlannedRun p = new_run(r.is_3d() ? *aggregate_ : *chain_, r.name());
        p.run = r;
        p.cost = expected_cost(r, n_spheres, n_grains);
        ParameterHandler &q = *p.prm;
        if (r.is_3d())
          {
            p.needs_pack = true;
            set(q, "Aggregate/Task", "creep");
            set(q, "Pack/Prepared pack file", pack_file);
            set(q, "Pack/Grain size scaling", exact(r.radius / r3d));
            set(q, "Creep/Temperature", exact(r.temperature));
            set(q, "Creep/Confining pressure", exact(r.pressure));
            set(q, "Creep/Film retardation f_r", exact(r.retardation));
          }
        else
          {
            const double s = r.radius / r1d;
            set(q, "Chain/Loading mode", r.geometry.substr(3));
            set(q, "Chain/Grain radius", exact(r.radius));
            for (const char *flat : {"Chain/Initial grain-grain flat radius", "Chain/Initial grain-wall flat radius"})
              set(q, flat, exact(s * std::stod(get(q, flat))));
            set(q, "Conditions/Temperature", exact(r.temperature));
            set(q, "Conditions/Pressure", exact(r.pressure));
            set(q, "Conditions/Film retardation f_r", exact(r.retardation));
          }
        runs.push_back(std::move(p));
      }
    for (PlannedRun &p : runs)
      {
        validate(p);
        p.settings = settings_of(parameters_text(*p.prm, p.command->name()));
      }
    return runs;
  }

  std::vector<StudyRecord> run_study(const std::vector<PlannedRun> &runs, MPI_Comm comm, std::ostream &log)
  {
    const int rank = dealii::Utilities::MPI::this_mpi_process(comm);
    const int size = dealii::Utilities::MPI::n_mpi_processes(comm);
    const std::string who = "pscreep study" + (size > 1 ? " [rank " + std::to_string(rank) + "]" : std::string()) + ": ";
    std::vector<RunState> states;
    for (const PlannedRun &p : runs)
      {
        try
          {
            states.push_back(survey(p));
          }
        catch (const std::exception &)  // an unreadable directory: run it again
          {
            states.push_back(RunState::stale);
          }
      }
    MPI_Barrier(comm);  // every rank has seen the directories as they were before any run

    std::vector<StudyRecord> mine(runs.size());
    std::vector<unsigned int> pending;
    std::vector<double> costs;
    bool pack_pending = false;
    for (unsigned int i = 0; i < runs.size(); ++i)
      if (states[i] == RunState::complete)
        {
          mine[i] = {RunStatus::cached, 0., -1};
          if (rank == 0) log << who << "cached " << runs[i].name << std::endl;
        }
      else if (runs[i].is_pack)
        pack_pending = true;
      else
        pending.push_back(i), costs.push_back(runs[i].cost);
    std::vector<double> initial(size, 0.);
    if (pack_pending) initial[0] = runs[0].cost;
    std::vector<unsigned int> order;
    const auto plan = longest_first_assignment(costs, size, initial);
    for (unsigned int k : plan[rank]) order.push_back(pending[k]);
    // Runs that do not need the pack first, so that no rank idles while rank 0 prepares it.
    std::stable_partition(order.begin(), order.end(), [&](unsigned int i) { return !runs[i].needs_pack; });

    MPI_Request pack_ready = MPI_REQUEST_NULL;
    bool pack_ok = true;
    if (pack_pending && rank == 0)
      {
        mine[0] = execute(runs[0], states[0], rank, log, who);
        pack_ok = mine[0].status != RunStatus::failed;
      }
    if (pack_pending) MPI_Ibarrier(comm, &pack_ready);  // rank 0 posts it once the pack is written
    bool waited = !pack_pending || rank == 0;
    for (unsigned int i : order)
      {
        if (runs[i].needs_pack && !waited)
          {
            MPI_Wait(&pack_ready, MPI_STATUS_IGNORE);
            waited = true;
            pack_ok = survey(runs[0]) == RunState::complete;
          }
        if (runs[i].needs_pack && !pack_ok)
          {
            mine[i] = {RunStatus::failed, 0., rank};
            log << who << "FAILED " << runs[i].name << ": the pack preparation failed (log: " << runs[0].directory
                << "/run.log)" << std::endl;
            continue;
          }
        mine[i] = execute(runs[i], states[i], rank, log, who);
      }
    if (pack_ready != MPI_REQUEST_NULL) MPI_Wait(&pack_ready, MPI_STATUS_IGNORE);

    // Every rank learns every record (each run has one owner; the others hold zeros).
    std::vector<int> status(runs.size()), owner(runs.size());
    std::vector<double> seconds(runs.size());
    for (std::size_t i = 0; i < runs.size(); ++i)
      status[i] = static_cast<int>(mine[i].status), owner[i] = mine[i].rank, seconds[i] = mine[i].seconds;
    MPI_Allreduce(MPI_IN_PLACE, status.data(), status.size(), MPI_INT, MPI_MAX, comm);
    MPI_Allreduce(MPI_IN_PLACE, owner.data(), owner.size(), MPI_INT, MPI_MAX, comm);
    MPI_Allreduce(MPI_IN_PLACE, seconds.data(), seconds.size(), MPI_DOUBLE, MPI_SUM, comm);
    std::vector<StudyRecord> all(runs.size());
    for (std::size_t i = 0; i < runs.size(); ++i) all[i] = {static_cast<RunStatus>(status[i]), seconds[i], owner[i]};
    return all;
  }
}  // namespace pscreep
