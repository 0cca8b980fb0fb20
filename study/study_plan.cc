#include "study_plan.h"

#include "../aggregate_dem/aggregate_command.h"
#include "../chain/chain_command.h"

#include "../common/input_error.h"
#include "../common/parameters.h"
#include "../common/run_directory.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <sstream>

namespace fs = std::filesystem;

namespace pscreep::study
{
  namespace
  {
    using dealii::ParameterHandler;

    /// Entries the matrix sets in every run: the study file must leave them alone.
    const std::vector<std::pair<std::string, std::string>> matrix_entries = {
      {"Aggregate/Task", "the study"},
      {"Pack/Prepared pack file", "the study (its pack/ run)"},
      {"Pack/Grain size scaling", "Study/Mean radii"},
      {"Creep/Temperature", "Study/Temperatures"},
      {"Creep/Confining pressure", "Study/Pressures"},
      {"Creep/Film retardation f_r", "Study/Film retardations"},
      {"Compaction/Pressures", "Study/Pressures"},
      {"Conditions/Temperature", "Study/Temperatures"},
      {"Conditions/Pressure", "Study/Pressures"},
      {"Conditions/Film retardation f_r", "Study/Film retardations"},
      {"Chain/Loading mode", "Study/Geometries"}};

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
            else set_entry(to, name, get_entry(from, name));
          }
      };
      walk(nlohmann::json::parse(json.str()), "");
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
  }  // namespace

  /// parameters.prm without its comments (code version, time stamp, "# default: ..."
  /// after a changed value, which the saved testing aids keep) and blank lines.
  std::string saved_settings(const std::string &text)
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

  StudyPlanner::StudyPlanner()
      : aggregate_(aggregate_dem::make_aggregate_command(false)), chain_(chain::make_chain_command())
  {
  }

  void StudyPlanner::declare_parameters(ParameterHandler &prm)
  {
    aggregate_->declare_parameters(prm);
    chain_->declare_parameters(prm);
    matrix_.add_parameters(prm);
  }

  namespace
  {
    /// The study file must leave the entries the matrix sets at their defaults.
    void require_matrix_entries_unset(ParameterHandler &study)
    {
      ParameterHandler defaults;
      StudyPlanner default_planner;
      default_planner.declare_parameters(defaults);
      for (const auto &[entry, owner] : matrix_entries)
        if (get_entry(study, entry) != get_entry(defaults, entry))
          throw InputError("'" + entry + "' is set by the study matrix (" + owner + "); remove it from the study file");
    }

    /// A run of `command` with every entry of the study file.
    PlannedRun new_run(std::unique_ptr<Command> command, const std::string &name, ParameterHandler &study,
                       const std::string &study_directory)
    {
      PlannedRun p;
      p.name = name;
      p.directory = (fs::path(study_directory) / name).string();
      p.command = std::move(command);
      p.prm = std::make_unique<ParameterHandler>();
      p.command->declare_parameters(*p.prm);
      copy_entries(study, *p.prm);
      return p;
    }

    /// The 3-D runs' pressures, ascending, after 0 (the stress-free prepared pack).
    std::vector<double> pressures_3d(const std::vector<StudyRun> &matrix_runs)
    {
      std::vector<double> pressures{0.};
      for (const StudyRun &r : matrix_runs)
        if (r.is_3d() && std::find(pressures.begin(), pressures.end(), r.pressure) == pressures.end())
          pressures.push_back(r.pressure);
      std::sort(pressures.begin(), pressures.end());
      return pressures;
    }

    /// The matrix's conditions of one run written into its parameters.
    void set_conditions(ParameterHandler &q, const StudyRun &r, double r3d, double r1d, const std::string &pack_file)
    {
      if (r.is_3d())
        {
          set_entry(q, "Aggregate/Task", "creep");
          set_entry(q, "Pack/Prepared pack file", pack_file);
          set_entry(q, "Pack/Grain size scaling", exact_text(r.radius / r3d));
          set_entry(q, "Creep/Temperature", exact_text(r.temperature));
          set_entry(q, "Creep/Confining pressure", exact_text(r.pressure));
          set_entry(q, "Creep/Film retardation f_r", exact_text(r.retardation));
          set_entry(q, "Loading/Path", r.loading_path());
          return;
        }
      const double s = r.radius / r1d;
      set_entry(q, "Chain/Loading mode", r.geometry.substr(3));
      set_entry(q, "Chain/Grain radius", exact_text(r.radius));
      for (const char *flat : {"Chain/Initial grain-grain flat radius", "Chain/Initial grain-wall flat radius"})
        set_entry(q, flat, exact_text(s * parse_double(flat, get_entry(q, flat))));
      set_entry(q, "Conditions/Temperature", exact_text(r.temperature));
      set_entry(q, "Conditions/Pressure", exact_text(r.pressure));
      set_entry(q, "Conditions/Film retardation f_r", exact_text(r.retardation));
    }

    /// Validates a run by its command before anything is written (its messages are dropped:
    /// they come again in the run's log); a 3-D run is checked on a generated pack.
    void validate_run(const PlannedRun &p, const std::string &pack_file)
    {
      std::ostringstream sink;
      std::streambuf *saved = std::cerr.rdbuf(sink.rdbuf());
      CommandOptions o;
      o.check_only = true;
      o.output_directory = p.directory;
      try
        {
          if (p.needs_pack) set_entry(*p.prm, "Pack/Prepared pack file", "");
          p.command->run(*p.prm, o);
          if (p.needs_pack) set_entry(*p.prm, "Pack/Prepared pack file", pack_file);
        }
      catch (const std::exception &e)
        {
          std::cerr.rdbuf(saved);
          throw InputError("run " + p.name + ": " + e.what());
        }
      std::cerr.rdbuf(saved);
    }
  }  // namespace

  std::vector<PlannedRun> StudyPlanner::plan(ParameterHandler &study, const std::string &study_directory) const
  {
    require_matrix_entries_unset(study);
    matrix_.validate();
    const auto number = [&study](const std::string &path) { return parse_double(path, get_entry(study, path)); };
    const double r3d = number("Pack/Mean radius"), r1d = number("Chain/Grain radius");
    const double n_spheres = number("Pack/Number of spheres"), n_grains = number("Chain/Number of grains");
    const std::vector<StudyRun> matrix_runs = study_matrix(matrix_, r3d, r1d);
    const fs::path dir = fs::absolute(study_directory).lexically_normal();
    const std::string pack_file = (dir / "pack" / "prepared_pack.h5").string();

    std::vector<PlannedRun> runs;
    const std::vector<double> pressures = pressures_3d(matrix_runs);
    if (pressures.size() > 1)
      {
        PlannedRun p = new_run(aggregate_dem::make_aggregate_command(false), "pack", study, study_directory);
        p.is_pack = true;
        set_entry(*p.prm, "Aggregate/Task", "prepare");
        set_entry(*p.prm, "Compaction/Pressures", exact_list_text(pressures));
        p.cost = preparation_cost(n_spheres);
        runs.push_back(std::move(p));
      }
    for (const StudyRun &r : matrix_runs)
      {
        PlannedRun p = new_run(r.is_3d() ? aggregate_dem::make_aggregate_command(false) : chain::make_chain_command(),
                               r.name(), study, study_directory);
        p.run = r;
        p.cost = expected_cost(r, n_spheres, n_grains);
        p.needs_pack = r.is_3d();
        set_conditions(*p.prm, r, r3d, r1d, pack_file);
        runs.push_back(std::move(p));
      }
    for (PlannedRun &p : runs)
      {
        validate_run(p, pack_file);
        p.settings = saved_settings(parameters_text(*p.prm, p.command->name()));
      }
    return runs;
  }
}  // namespace pscreep::study
