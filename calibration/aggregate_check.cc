#include "aggregate_check.h"

#include "../laws/eq7_calibrated_file.h"

#include "../aggregate_dem/aggregate_command.h"
#include "../common/input_error.h"
#include "../common/physical_ranges.h"

#include <deal.II/base/parameter_handler.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

namespace pscreep::calibration
{
  namespace
  {
    namespace fs = std::filesystem;
    using dealii::ParameterHandler;
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;
    using dealii::Patterns::List;

    /// One `pscreep aggregate` run with its own parameter set: the aggregate's defaults, the
    /// calibration's Material entries, then `entries`.
    nlohmann::json run_aggregate(ParameterHandler &calibration,
                                 const std::vector<std::pair<std::string, std::string>> &entries,
                                 const std::string &directory)
    {
      std::unique_ptr<Command> command = aggregate_dem::make_aggregate_command();
      ParameterHandler prm;
      command->declare_parameters(prm);
      std::ostringstream json;
      prm.print_parameters(json, ParameterHandler::OutputStyle::ShortJSON);
      for (const auto &item : nlohmann::json::parse(json.str())["Material"].items())
        set_entry(prm, "Material/" + item.key(), get_entry(calibration, "Material/" + item.key()));
      for (const auto &[path, value] : entries) set_entry(prm, path, value);
      CommandOptions options;
      options.output_directory = directory;
      if (command->run(prm, options) != 0)
        throw ConvergenceError("aggregate check: the run in " + directory + " failed");
      std::ifstream in(fs::path(directory) / "summary.json");
      return nlohmann::json::parse(in);
    }
  }  // namespace

  void AggregateCheckParameters::add_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Aggregate check");
    add_parameter(prm, "Enable", enabled, "-",
                  "Also run the 3-D creep of one prepared pack with the default and with the calibrated law, "
                  "and put their times side by side in the report (about a minute at 240 spheres).");
    add_parameter(prm, "Number of spheres", spheres, "-", "Spheres of the pack (Pack/Number of spheres).", Integer(1));
    add_parameter(prm, "Seed", seed, "-", "Seed of the pack (Pack/Seed).", Integer(0));
    add_parameter(prm, "Temperature", temperature, "K", "Temperature of the creep runs.", Double(0.));
    add_parameter(prm, "Confining pressure", pressure, "Pa", "Confining pressure of the creep runs.", Double(0.));
    add_parameter(prm, "Film retardations", film_retardations, "-", "One pair of runs (default, calibrated) per f_r.",
                  List(Double(0.)));
    add_parameter(prm, "Report strains", report_strains, "-", "Strains at which the report gives the time.",
                  List(Double(0.)));
    add_parameter(prm, "Stop porosity", stop_porosity, "-", "The runs stop at this porosity (its time is reported).",
                  Double(0., 1.));
    prm.leave_subsection();
  }

  void AggregateCheckParameters::validate() const
  {
    if (!enabled) return;
    film_retardations.check("Aggregate check/Film retardations");
    report_strains.check("Aggregate check/Report strains");
    if (film_retardations.empty()) throw InputError("Aggregate check/Film retardations: give at least one f_r");
    require_temperature("Aggregate check/Temperature", temperature);
    require_pressure("Aggregate check/Confining pressure", pressure);
    for (double fr : film_retardations) require_retardation("Aggregate check/Film retardations", fr);
    require_count("Aggregate check/Number of spheres", spheres, 1000000);
    if (!(stop_porosity > 0.)) throw_out_of_range("Aggregate check/Stop porosity", stop_porosity, "in (0, 1)");
  }

  nlohmann::json run_aggregate_check(const AggregateCheckParameters &check, ParameterHandler &calibration,
                                     const std::string &law_file, const std::string &directory)
  {
    fs::remove_all(directory);
    const std::string pack_dir = (fs::absolute(directory) / "pack").string(), law = fs::absolute(law_file).string();
    const std::vector<std::pair<std::string, std::string>> pack = {
      {"Pack/Number of spheres", std::to_string(check.spheres)}, {"Pack/Seed", std::to_string(check.seed)}};
    auto prepare = pack;
    prepare.push_back({"Aggregate/Task", "prepare"});
    prepare.push_back({"Compaction/Pressures", "0, " + exact_text(check.pressure)});
    prepare.push_back({"Output/Write VTP", "false"});
    std::cerr << "pscreep calibrate: aggregate check: preparing " << check.spheres << " spheres in " << pack_dir
              << "\n";
    run_aggregate(calibration, prepare, pack_dir);

    nlohmann::json runs = nlohmann::json::array();
    for (const double fr : check.film_retardations)
      for (const std::string which : {"eq7_default", "eq7_calibrated"})
        {
          const std::string name = which + "_fr" + exact_text(fr);
          const std::string run_dir = (fs::path(directory) / name).string();
          auto creep = pack;
          creep.insert(creep.end(), {{"Aggregate/Task", "creep"},
                                     {"Pack/Prepared pack file", (fs::path(pack_dir) / "prepared_pack.h5").string()},
                                     {"Creep/Temperature", exact_text(check.temperature)},
                                     {"Creep/Confining pressure", exact_text(check.pressure)},
                                     {"Creep/Film retardation f_r", exact_text(fr)},
                                     {"Creep/Stop porosity", exact_text(check.stop_porosity)},
                                     {"Creep/Report strains", exact_list_text(check.report_strains)},
                                     {"Creep/Report porosities", exact_text(check.stop_porosity)},
                                     {"Output/Write VTP", "false"}});
          if (which == "eq7_calibrated")
            {
              creep.push_back({"Rate law/Model", laws::read_calibrated_law_file(law, "calibrated law file").model()});
              creep.push_back({"Rate law/Coefficients file", law});
            }
          std::cerr << "pscreep calibrate: aggregate check: creep with " << which << ", f_r = " << fr << "\n";
          const nlohmann::json s = run_aggregate(calibration, creep, run_dir);
          runs.push_back({{"law", which},
                          {"film_retardation", fr},
                          {"time_at_strain", s["time_at_strain"]},
                          {"time_at_porosity", s["time_at_porosity"]},
                          {"rate_law_validity", s["rate_law_validity"]},
                          {"contacts_at_end", s["final"]["contacts"]},
                          {"directory", name}});
        }
    return {{"conditions",
             {{"spheres", check.spheres},
              {"seed", check.seed},
              {"temperature", check.temperature},
              {"confining_pressure", check.pressure},
              {"stop_porosity", check.stop_porosity}}},
            {"runs", runs},
            {"units", {{"time", "s"}, {"temperature", "K"}, {"confining_pressure", "Pa"}}}};
  }

  std::string aggregate_check_markdown(const nlohmann::json &check)
  {
    const nlohmann::json &c = check["conditions"];
    std::ostringstream s;
    s << "## What the calibration changes for the aggregate\n\n"
      << "3-D creep of one prepared pack (" << c["spheres"].get<unsigned int>() << " spheres, seed "
      << c["seed"].get<long>() << ") at " << c["temperature"].get<double>() << " K and "
      << c["confining_pressure"].get<double>() / 1e6 << " MPa, with the default and with the calibrated law: "
      << "time (s) to each strain and to the stop porosity. Contacts outside: those whose a or mean stress lie "
         "outside the calibrated ranges, at the start / the end of the run.\n\n";
    const nlohmann::json &first = check["runs"].front();
    s << "| law | f_r |";
    for (const auto &t : first["time_at_strain"].items()) s << " strain " << t.key() << " |";
    for (const auto &t : first["time_at_porosity"].items()) s << " porosity " << t.key() << " |";
    s << " contacts outside |\n|---|---|";
    for (std::size_t i = 0; i < first["time_at_strain"].size() + first["time_at_porosity"].size() + 1; ++i) s << "---|";
    s << "\n" << std::setprecision(4);
    for (const nlohmann::json &r : check["runs"])
      {
        s << "| " << r["law"].get<std::string>() << " | " << r["film_retardation"].get<double>() << " |";
        for (const char *key : {"time_at_strain", "time_at_porosity"})
          for (const auto &t : r[key].items())
            {
              if (t.value().is_number()) s << " " << t.value().get<double>() << " |";
              else s << " n/a |";
            }
        const nlohmann::json &v = r["rate_law_validity"];
        if (v.contains("contacts_outside_at_start"))
          s << " " << v["contacts_outside_at_start"].get<std::size_t>() << " / "
            << v["contacts_outside_at_end"].get<std::size_t>() << " of " << r["contacts_at_end"].get<std::size_t>()
            << " |\n";
        else s << " - |\n";
      }
    return s.str();
  }
}  // namespace pscreep::calibration
