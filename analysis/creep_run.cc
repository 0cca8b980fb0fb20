#include "creep_run.h"

#include "../common/hdf5_checksum.h"
#include "../common/hdf5_file.h"
#include "../common/input_error.h"
#include "../common/parameters.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <sstream>

namespace fs = std::filesystem;

namespace pscreep::analysis
{
  namespace
  {
    std::vector<double> dataset(const HDF5File &h5, const std::string &name, const std::string &directory)
    {
      if (!h5.exists(name)) throw DamagedRun("run " + directory + ": results.h5 has no dataset " + name);
      return h5.read(name);
    }

    void check_series(const CreepRun &run)
    {
      const std::string &d = run.directory;
      if (run.time.size() != run.strain.size() || (!run.porosity.empty() && run.porosity.size() != run.time.size()))
        throw DamagedRun("run " + d + ": time, strain and porosity series differ in length");
      for (std::size_t i = 0; i < run.time.size(); ++i)
        if (!std::isfinite(run.time[i]) || !std::isfinite(run.strain[i]) ||
            (i > 0 && !(run.time[i] >= run.time[i - 1])))
          throw DamagedRun("run " + d + ": /time_series/time decreases, or time or strain is not a number, at state " +
                           std::to_string(i));
      const auto positive = std::count_if(run.strain.begin(), run.strain.end(), [](double e) { return e > 0.; });
      if (positive < 8)
        throw InputError("run " + d + ": fewer than 8 recorded states with positive strain (" +
                         std::to_string(positive) + "): too short to analyse");
    }
    // A run directory: results.h5 beside summary.json, or either of them where the other is
    // missing or summary.json names a creep command (a damaged run, reported as such).
    bool holds_creep_run(const fs::path &d)
    {
      const bool summary = fs::exists(d / "summary.json"), results = fs::exists(d / "results.h5");
      if (results) return true;
      if (!summary) return false;
      try
        {
          const auto s = nlohmann::json::parse(read_text_file((d / "summary.json").string()));
          const std::string command = s.value("command", std::string());
          return command == "aggregate" || command == "chain";
        }
      catch (const std::exception &)
        {
          return true;  // unreadable: damaged
        }
    }
  }  // namespace

  CreepRun read_creep_run(const std::string &directory, const std::string &name)
  {
    const fs::path d(directory);
    for (const char *f : {"summary.json", "results.h5"})
      if (!fs::exists(d / f)) throw DamagedRun("run " + directory + ": no " + f);
    nlohmann::json summary;
    try
      {
        summary = nlohmann::json::parse(read_text_file((d / "summary.json").string()));
      }
    catch (const std::exception &e)
      {
        throw DamagedRun("run " + directory + ": summary.json is not valid JSON");
      }
    const std::string command = summary.value("command", std::string());
    if (command != "aggregate" && command != "chain")
      throw InputError("run " + directory + ": summary.json command '" + command +
                       "' is not a creep run (aggregate or chain)");
    if (command == "aggregate" && summary.value("task", std::string("creep")) != "creep")
      throw NotACreepRun("run " + directory + ": an aggregate run that is not a creep run (Aggregate/Task != creep)");

    CreepRun run;
    run.name = name;
    run.directory = directory;
    run.conditions =
      read_conditions(summary.value("conditions", nlohmann::json()), "run " + directory + ": summary.json");
    try
      {
        verify_hdf5_content_checksum((d / "results.h5").string(), "results.h5");
      }
    catch (const InputError &e)
      {
        throw DamagedRun("run " + directory + ": " + e.what());
      }
    try
      {
        const HDF5File h5((d / "results.h5").string(), HDF5File::Mode::read_only);
        run.time = dataset(h5, "/time_series/time", directory);
        run.strain = dataset(h5, "/time_series/strain", directory);
        if (h5.exists("/time_series/porosity")) run.porosity = h5.read("/time_series/porosity");
        for (const char *m : {"coordination_without_rattlers", "N_mean", "N_std", "grain_grain/a_mean"})
          if (h5.exists(std::string("/time_series/") + m))
            {
              auto v = h5.read(std::string("/time_series/") + m);
              if (v.size() == run.time.size()) run.microstructure[m] = std::move(v);
            }
      }
    catch (const InputError &)
      {
        throw;
      }
    catch (const std::exception &e)
      {
        throw DamagedRun("run " + directory + ": cannot read results.h5 (" + e.what() + ")");
      }
    check_series(run);
    return run;
  }

  std::vector<std::string> find_run_directories(const std::string &study_directory, const std::string &excluded)
  {
    std::vector<std::string> found;
    const fs::path ex = excluded.empty() ? fs::path() : fs::weakly_canonical(excluded);
    for (auto it = fs::recursive_directory_iterator(study_directory); it != fs::recursive_directory_iterator(); ++it)
      {
        if (!it->is_directory()) continue;
        if (!ex.empty() && fs::weakly_canonical(it->path()) == ex)
          {
            it.disable_recursion_pending();
            continue;
          }
        if (it.depth() >= 2) it.disable_recursion_pending();
        if (holds_creep_run(it->path())) found.push_back(it->path().string());
      }
    if (holds_creep_run(study_directory)) found.push_back(study_directory);
    std::sort(found.begin(), found.end());
    return found;
  }
}  // namespace pscreep::analysis
