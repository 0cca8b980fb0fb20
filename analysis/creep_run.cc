#include "creep_run.h"

#include "../common/hdf5_file.h"
#include "../common/input_error.h"
#include "../common/parameters.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <numeric>
#include <sstream>

namespace fs = std::filesystem;

namespace pscreep::analysis
{
  namespace
  {
    std::string trim(const std::string &s)
    {
      const auto b = s.find_first_not_of(" \t\r");
      if (b == std::string::npos) return "";
      return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
    }

    double number(const std::map<std::string, std::string> &p, const std::string &key,
                  const std::string &directory)
    {
      const auto it = p.find(key);
      if (it == p.end())
        throw InputError("run " + directory + ": parameters.prm has no entry '" + key + "'");
      try
        {
          return std::stod(it->second);
        }
      catch (const std::exception &)
        {
          throw InputError("run " + directory + ": parameters.prm entry '" + key + "' = '" + it->second +
                           "' is not a number");
        }
    }

    std::vector<double> dataset(const HDF5File &h5, const std::string &name, const std::string &directory)
    {
      if (!h5.exists(name)) throw InputError("run " + directory + ": results.h5 has no dataset " + name);
      return h5.read(name);
    }

    CreepConditions aggregate_conditions(const std::map<std::string, std::string> &p, const HDF5File &h5,
                                         const std::string &dir)
    {
      const auto task = p.find("Aggregate/Task");
      if (task == p.end() || task->second != "creep")
        throw NotACreepRun("run " + dir + ": an aggregate run that is not a creep run (Aggregate/Task != creep)");
      CreepConditions c;
      c.geometry = "3d";
      c.temperature = number(p, "Creep/Temperature", dir);
      c.pressure = number(p, "Creep/Confining pressure", dir);
      c.film_retardation = number(p, "Creep/Film retardation f_r", dir);
      // The final pack's radii (dissolution truncates spheres, it does not change r); else
      // the generated distribution's mean times the grain-size scaling.
      if (h5.exists("/final/radius"))
        {
          const auto r = h5.read("/final/radius");
          c.mean_radius = std::accumulate(r.begin(), r.end(), 0.) / std::max<std::size_t>(1, r.size());
        }
      else
        c.mean_radius = number(p, "Pack/Mean radius", dir) * number(p, "Pack/Grain size scaling", dir);
      return c;
    }

    CreepConditions chain_conditions(const std::map<std::string, std::string> &p, const std::string &dir)
    {
      CreepConditions c;
      const auto mode = p.find("Chain/Loading mode");
      c.geometry = "1d_" + (mode == p.end() ? std::string("oedometric") : mode->second);
      c.temperature = number(p, "Conditions/Temperature", dir);
      c.pressure = number(p, "Conditions/Pressure", dir);
      c.film_retardation = number(p, "Conditions/Film retardation f_r", dir);
      c.mean_radius = number(p, "Chain/Grain radius", dir);
      return c;
    }

    void check_series(const CreepRun &run)
    {
      const std::string &d = run.directory;
      if (run.time.size() != run.strain.size() || (!run.porosity.empty() && run.porosity.size() != run.time.size()))
        throw InputError("run " + d + ": time, strain and porosity series differ in length");
      for (std::size_t i = 1; i < run.time.size(); ++i)
        if (!(run.time[i] >= run.time[i - 1]))
          throw InputError("run " + d + ": /time_series/time decreases (or is not a number) at state " +
                           std::to_string(i));
      const auto positive = std::count_if(run.strain.begin(), run.strain.end(), [](double e) { return e > 0.; });
      if (positive < 8)
        throw InputError("run " + d + ": fewer than 8 recorded states with positive strain (" +
                         std::to_string(positive) + "): too short to analyse");
    }
  }  // namespace

  std::map<std::string, std::string> read_parameter_entries(const std::string &path)
  {
    std::istringstream in(read_text_file(path));
    std::map<std::string, std::string> entries;
    std::vector<std::string> sections;
    std::string line;
    while (std::getline(in, line))
      {
        line = trim(line.substr(0, line.find('#')));
        if (line.rfind("subsection ", 0) == 0) sections.push_back(trim(line.substr(11)));
        else if (line == "end" && !sections.empty()) sections.pop_back();
        else if (line.rfind("set ", 0) == 0 && line.find('=') != std::string::npos)
          {
            std::string key;
            for (const auto &s : sections) key += s + "/";
            const auto eq = line.find('=');
            entries[key + trim(line.substr(4, eq - 4))] = trim(line.substr(eq + 1));
          }
      }
    return entries;
  }

  CreepRun read_creep_run(const std::string &directory, const std::string &name)
  {
    const fs::path d(directory);
    for (const char *f : {"summary.json", "parameters.prm", "results.h5"})
      if (!fs::exists(d / f)) throw InputError("run " + directory + ": no " + f);
    nlohmann::json summary;
    try
      {
        summary = nlohmann::json::parse(read_text_file((d / "summary.json").string()));
      }
    catch (const nlohmann::json::exception &e)
      {
        throw InputError("run " + directory + ": summary.json is not valid JSON");
      }
    const std::string command = summary.value("command", std::string());
    if (command != "aggregate" && command != "chain")
      throw InputError("run " + directory + ": summary.json command '" + command +
                       "' is not a creep run (aggregate or chain)");
    const auto p = read_parameter_entries((d / "parameters.prm").string());

    CreepRun run;
    run.name = name;
    run.directory = directory;
    try
      {
        const HDF5File h5((d / "results.h5").string(), HDF5File::Mode::read_only);
        run.conditions = command == "chain" ? chain_conditions(p, directory) : aggregate_conditions(p, h5, directory);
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
        throw InputError("run " + directory + ": cannot read results.h5 (" + e.what() + ")");
      }
    for (double x : {run.conditions.temperature, run.conditions.pressure, run.conditions.film_retardation,
                     run.conditions.mean_radius})
      if (!(x > 0.)) throw InputError("run " + directory + ": T, p, f_r and the grain radius must be > 0");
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
        if (fs::exists(it->path() / "summary.json") && fs::exists(it->path() / "results.h5"))
          found.push_back(it->path().string());
      }
    if (fs::exists(fs::path(study_directory) / "summary.json") && fs::exists(fs::path(study_directory) / "results.h5"))
      found.push_back(study_directory);
    std::sort(found.begin(), found.end());
    return found;
  }
}  // namespace pscreep::analysis
