#include "sweep.h"

#include "../common/hdf5_checksum.h"
#include "../common/hdf5_file.h"
#include "../common/input_error.h"
#include "../common/work_distribution.h"

#include <deal.II/base/mpi.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <sstream>

namespace pscreep::calibration
{
  namespace fs = std::filesystem;

  std::string case_file(const std::string &dir, const CalibrationCase &c)
  {
    return (fs::path(dir) / (c.id() + ".h5")).string();
  }

  double expected_case_cost(const CalibrationCase &c)
  {
    // Steps at the increment limit (a fixed fraction of a^2/R) to a fixed Delta u / R scale as
    // R^2 / a^2, and the Hertz radius a goes as (N R)^(1/3).
    const Eq7TrajectoryCase &k = c.conditions;
    const double steps = std::pow(k.grain_radius / 40e-6, 4. / 3.) * std::pow(k.force / 0.5, -2. / 3.);
    return (k.family == ContactFamily::grain_wall ? 2.5 : 1.) * (k.film_retardation < 0.1 ? 2. : 1.) * steps;
  }

  bool fem_keys_match(const std::string &stored, const std::string &current)
  {
    if (stored == current) return true;
    auto without_limits = [](const std::string &key) {
      nlohmann::json j = nlohmann::json::parse(key, nullptr, false);
      if (j.is_discarded() || !j.contains("Time stepping")) return j;
      j["Time stepping"].erase("Maximum number of steps");
      j["Time stepping"].erase("Checkpoint interval");
      return j;
    };
    const nlohmann::json a = without_limits(stored);
    return !a.is_discarded() && a == without_limits(current);
  }

  namespace
  {
    /// One progress line of a rank, written in one piece when it goes out of scope: the ranks
    /// share stderr, and a line written piecewise interleaves with another rank's.
    class RankLine
    {
    public:
      RankLine(std::ostream &log, unsigned int rank) : log_(log) { line_ << "calibrate [rank " << rank << "]: "; }
      ~RankLine()
      {
        line_ << '\n';
        log_ << line_.str() << std::flush;
      }
      template <typename T>
      RankLine &operator<<(const T &x)
      {
        line_ << x;
        return *this;
      }

    private:
      std::ostream &log_;
      std::ostringstream line_;
    };

    RankLine say(std::ostream &log, unsigned int rank) { return RankLine(log, rank); }

    bool cached(const std::string &file, const std::string &fem_key)
    {
      if (!fs::exists(file)) return false;
      try
        {
          verify_hdf5_content_checksum(file, file);
          HDF5File h5(file, HDF5File::Mode::read_only);
          return fem_keys_match(h5.read_attribute("/", "fem_key"), fem_key) && h5.exists("/series/time");
        }
      catch (const std::exception &)
        {
          return false;  // unreadable: compute again
        }
    }

    void write_case(const std::string &file, const CalibrationCase &c, const ContactRunSeries &s,
                    const std::string &fem_key, double seconds, double cpu_seconds)
    {
      const std::string tmp = file + ".tmp";
      {
        HDF5File h5(tmp, HDF5File::Mode::create);
        h5.write_attribute("/", "fem_key", fem_key);
        h5.write_attribute("/", "case", c.id());
        h5.write_attribute("/", "wall_seconds", std::to_string(seconds));
        h5.write_attribute("/", "cpu_seconds", std::to_string(cpu_seconds));  // of this rank's process
        s.write(h5, "/series");
      }
      add_hdf5_content_checksum(tmp);
      fs::rename(tmp, file);
    }
  }  // namespace

  SweepResult run_sweep(const std::vector<CalibrationCase> &cases, const CaseRunner &runner, const std::string &dir,
                        const std::string &fem_key, MPI_Comm comm, std::ostream &log)
  {
    const unsigned int rank = dealii::Utilities::MPI::this_mpi_process(comm);
    const unsigned int size = dealii::Utilities::MPI::n_mpi_processes(comm);
    if (rank == 0) fs::create_directories(dir);
    MPI_Barrier(comm);

    // Rank 0 looks at the cache once, so that every rank hands out the same assignment; a
    // cached case costs nothing.
    std::vector<int> is_cached(cases.size(), 0);
    if (rank == 0)
      for (std::size_t i = 0; i < cases.size(); ++i) is_cached[i] = cached(case_file(dir, cases[i]), fem_key) ? 1 : 0;
    if (!cases.empty()) MPI_Bcast(is_cached.data(), static_cast<int>(cases.size()), MPI_INT, 0, comm);
    std::vector<double> costs(cases.size());
    for (std::size_t i = 0; i < cases.size(); ++i) costs[i] = is_cached[i] ? 0. : expected_case_cost(cases[i]);
    const std::vector<std::vector<unsigned int>> plan = longest_first_assignment(costs, size);

    unsigned int computed = 0, reused = 0, failed = 0;
    std::string first_failure;
    for (const unsigned int i : plan[rank])
      {
        const std::string file = case_file(dir, cases[i]);
        if (is_cached[i])
          {
            ++reused;
            continue;
          }
        say(log, rank) << "case " << i + 1 << "/" << cases.size() << " " << cases[i].id();
        const auto start = std::chrono::steady_clock::now();
        const std::clock_t cpu_start = std::clock();
        try
          {
            const ContactRunSeries s = runner(cases[i]);
            s.validate("case " + cases[i].id());
            const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            const double cpu = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
            write_case(file, cases[i], s, fem_key, sec, cpu);
            say(log, rank) << "case " << cases[i].id() << " done in " << sec << " s (" << cpu << " s CPU, "
                           << s.time.size() << " steps)";
            ++computed;
          }
        catch (const std::exception &e)
          {
            ++failed;
            if (first_failure.empty()) first_failure = cases[i].id() + ": " + e.what();
            say(log, rank) << "case " << cases[i].id() << " FAILED: " << e.what();
          }
      }
    SweepResult result;
    result.computed = dealii::Utilities::MPI::sum(computed, comm);
    result.reused = dealii::Utilities::MPI::sum(reused, comm);
    const unsigned int total_failed = dealii::Utilities::MPI::sum(failed, comm);
    if (total_failed > 0)
      throw ConvergenceError(
        std::to_string(total_failed) + " calibration case(s) failed" +
        (first_failure.empty() ? std::string(" on another rank") : std::string(", first: ") + first_failure) +
        "; the others are cached in '" + dir + "': fix the case settings and run again to resume");
    result.series = read_cached_cases(cases, dir);
    return result;
  }

  std::vector<ContactRunSeries> read_cached_cases(const std::vector<CalibrationCase> &cases, const std::string &dir)
  {
    std::vector<ContactRunSeries> out;
    for (const CalibrationCase &c : cases)
      {
        const std::string file = case_file(dir, c);
        if (!fs::exists(file))
          throw InputError("calibration case '" + c.id() + "' is not in '" + dir +
                           "': run 'pscreep calibrate' first (or resume it)");
        const std::string what = "cached calibration case '" + file + "'";
        verify_hdf5_content_checksum(file, what);
        try
          {
            HDF5File h5(file, HDF5File::Mode::read_only);
            out.push_back(ContactRunSeries::read(h5, "/series"));
          }
        catch (const std::exception &e)
          {
            throw InputError(what + " cannot be read: " + e.what());
          }
        out.back().validate(what);
      }
    return out;
  }
}  // namespace pscreep::calibration
