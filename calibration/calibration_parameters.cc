#include "calibration_parameters.h"

#include "fem_case_runner.h"

#include "../common/input_error.h"
#include "../common/physical_ranges.h"
#include "../common/parameters.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <sstream>

namespace pscreep
{
  using dealii::Patterns::Bool;
  using dealii::Patterns::Integer;
  using dealii::Patterns::List;
  using dealii::Patterns::Double;

  namespace
  {
    // The six lists of a case matrix; `defaults` empty: a list left empty takes the
    // Calibration section's list (the Validation section).
    void declare_matrix_lists(dealii::ParameterHandler &prm, bool validation)
    {
      const std::string of = validation ? " of the held-out validation cases (empty: those of Calibration)"
                                        : " of the matrix";
      auto d = [&](const char *value) { return validation ? std::string() : std::string(value); };
      declare_entry(prm, "Contact families", d("grain-grain"), List(dealii::Patterns::Selection("grain-grain|grain-wall")),
                    "-", "Contact families" + of + ": two identical grains, or a grain on an insoluble wall.");
      declare_entry(prm, "Grain radii", d("40e-6"), List(Double(0.)), "m", "Grain radii R" + of + ".");
      declare_entry(prm, "Forces", d("0.5"), List(Double(0.)), "N", "Constant normal forces N" + of + ".");
      declare_entry(prm, "Initial flat radii", d("0"), List(Double(0.)), "m",
                    "Initial flat radii a0" + of + " (0: start from a Hertz contact).");
      declare_entry(prm, "Temperatures", d("873"), List(Double(0.)), "K", "Temperatures T" + of + ".");
      declare_entry(prm, "Film retardations", d("1, 1e-3"), List(Double(0.)), "-", "Film retardation factors f_r" + of + ".");
    }

    struct MatrixLists
    {
      std::vector<ContactFamily> families;
      std::vector<double> radii, forces, flats, temperatures, retardations;
      bool empty() const
      {
        return families.empty() && radii.empty() && forces.empty() && flats.empty() && temperatures.empty() &&
               retardations.empty();
      }
    };

    std::vector<double> positive_list(dealii::ParameterHandler &prm, const std::string &section,
                                      const std::string &name, const std::string &unit, bool allow_zero = false)
    {
      const std::string full = section + "/" + name;
      const std::vector<double> v = parse_double_list(full, prm.get(name));
      for (std::size_t i = 0; i < v.size(); ++i)
        for (std::size_t k = 0; k < i; ++k)
          if (v[i] == v[k]) throw_out_of_range(full, v[i], "listed once (it appears twice)");
      for (double x : v)
        if (allow_zero ? x < 0. : !(x > 0.)) throw_out_of_range(full, x, allow_zero ? ">= 0 " + unit : "> 0 " + unit);
      return v;
    }

    std::vector<ContactFamily> family_list(dealii::ParameterHandler &prm, const std::string &section)
    {
      std::vector<ContactFamily> families;
      std::istringstream in(prm.get("Contact families"));
      for (std::string f; std::getline(in, f, ',');)
        {
          f.erase(0, f.find_first_not_of(' '));
          f.erase(f.find_last_not_of(' ') + 1);
          if (f.empty()) continue;
          const ContactFamily family = parse_family(section + "/Contact families", f);
          if (std::find(families.begin(), families.end(), family) != families.end())
            throw InputError("parameter '" + section + "/Contact families': '" + f + "' is listed twice");
          families.push_back(family);
        }
      return families;
    }

    // Reads the lists of the current subsection `section` (possibly empty).
    MatrixLists read_matrix_lists(dealii::ParameterHandler &prm, const std::string &section)
    {
      MatrixLists m;
      m.families = family_list(prm, section);
      m.radii = positive_list(prm, section, "Grain radii", "m");
      m.forces = positive_list(prm, section, "Forces", "N");
      m.flats = positive_list(prm, section, "Initial flat radii", "m", true);
      m.temperatures = positive_list(prm, section, "Temperatures", "K");
      m.retardations = positive_list(prm, section, "Film retardations", "");
      for (double T : m.temperatures) require_temperature(section + "/Temperatures", T);
      for (double fr : m.retardations) require_retardation(section + "/Film retardations", fr);
      for (double R : m.radii)
        for (double a0 : m.flats)
          if (!(a0 < R))
            throw_out_of_range(section + "/Initial flat radii", a0, "< the grain radius " + std::to_string(R) + " m");
      return m;
    }

    template <typename T>
    void require_listed(const std::vector<T> &v, const std::string &section, const std::string &name)
    {
      if (v.empty()) throw InputError("parameter '" + section + "/" + name + "' is empty: give at least one value");
    }

    std::vector<CalibrationCase> cases_of(const MatrixLists &m)
    {
      return case_matrix(m.families, m.radii, m.forces, m.flats, m.temperatures, m.retardations);
    }
  }  // namespace

  std::vector<CalibrationCase> CalibrationSettings::all_cases() const
  {
    std::vector<CalibrationCase> all = cases;
    all.insert(all.end(), validation_cases.begin(), validation_cases.end());
    return all;
  }

  void declare_calibration_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Calibration");
    declare_matrix_lists(prm, false);
    declare_entry(prm, "Samples per case", "40", Integer(3), "-",
                  "Fit samples per case (equal weight per case): convergence levels uniform in ln from 1% of the "
                  "case's final centre convergence to the final one (objective convergence time), or radii "
                  "uniform in ln a over the evolution (objective dissolution rate).");
    declare_entry(prm, "Fit objective", "convergence time", dealii::Patterns::Selection("convergence time|dissolution rate"),
                  "-",
                  "convergence time: the FEM's time to reach each centre-convergence level against the "
                  "aggregate's one-contact model (rate law + Digby + cap geometry) integrated from the same "
                  "state; dissolution rate: the FEM's d(Delta u)/dt at its own contact radius.");
    declare_entry(prm, "Level spacing", "linear", dealii::Patterns::Selection("linear|logarithmic"), "-",
                  "Objective convergence time: the levels from 1% of a case's final convergence to the final one, "
                  "uniform in c (linear: the mature contact, where aggregate strains of several % live, dominates) "
                  "or in ln c (logarithmic: every factor of growth weighs the same, the young contact as much as "
                  "the mature one).");
    declare_entry(prm, "Fit transition exponent", "false", Bool(), "-",
                  "Also fit the shape parameter q of the resistance combination (R_d^q + R_f^q)^(1/q).");
    prm.leave_subsection();
    prm.enter_subsection("Validation");
    declare_matrix_lists(prm, true);
    prm.leave_subsection();
    prm.enter_subsection("Report");
    declare_entry(prm, "Convergence levels", "0.01, 0.02, 0.05", List(Double(0.)), "-",
                  "Levels of the total centre convergence / R at which the report gives the time to reach "
                  "them, FEM and laws.");
    prm.leave_subsection();
    declare_fem_case_parameters(prm);
  }

  CalibrationSettings parse_calibration_parameters(dealii::ParameterHandler &prm)
  {
    CalibrationSettings s;
    prm.enter_subsection("Calibration");
    const MatrixLists calibration = read_matrix_lists(prm, "Calibration");
    const std::string c = "Calibration";
    require_listed(calibration.families, c, "Contact families");
    require_listed(calibration.radii, c, "Grain radii");
    require_listed(calibration.forces, c, "Forces");
    require_listed(calibration.flats, c, "Initial flat radii");
    require_listed(calibration.temperatures, c, "Temperatures");
    require_listed(calibration.retardations, c, "Film retardations");
    s.samples_per_case = prm.get_integer("Samples per case");
    s.fit.objective = prm.get("Fit objective") == "dissolution rate" ? Eq7FitSettings::Objective::dissolution_rate
                                                                      : Eq7FitSettings::Objective::convergence_time;
    s.fit.fit_transition_exponent = prm.get_bool("Fit transition exponent");
    s.fit.logarithmic_levels = prm.get("Level spacing") == "logarithmic";
    prm.leave_subsection();
    s.cases = cases_of(calibration);

    prm.enter_subsection("Validation");
    MatrixLists validation = read_matrix_lists(prm, "Validation");
    prm.leave_subsection();
    if (!validation.empty())
      {
        auto inherit = [](auto &v, const auto &from) {
          if (v.empty()) v = from;
        };
        inherit(validation.families, calibration.families);
        inherit(validation.radii, calibration.radii);
        inherit(validation.forces, calibration.forces);
        inherit(validation.flats, calibration.flats);
        inherit(validation.temperatures, calibration.temperatures);
        inherit(validation.retardations, calibration.retardations);
        for (double R : validation.radii)
          for (double a0 : validation.flats)
            if (!(a0 < R))
              throw_out_of_range("Validation/Initial flat radii", a0, "< the grain radius " + std::to_string(R) + " m");
        s.validation_cases = cases_of(validation);
        for (const CalibrationCase &v : s.validation_cases)
          for (const CalibrationCase &k : s.cases)
            if (v.id() == k.id())
              throw InputError("validation case " + v.id() +
                               " is also in the calibration matrix: a held-out case must differ from every fitted one");
      }

    prm.enter_subsection("Report");
    s.report_convergence_fractions = parse_double_list("Report/Convergence levels", prm.get("Convergence levels"));
    prm.leave_subsection();
    for (double f : s.report_convergence_fractions)
      if (!(f > 0. && f < 1.)) throw_out_of_range("Report/Convergence levels", f, "in (0, 1)");
    s.material.parse_parameters(prm);
    // Samples, their Jacobian rows and the report: about 200 bytes per sample.
    require_count("Calibration/Samples per case", s.samples_per_case, 100000);
    require_memory("Calibration/Samples per case", s.samples_per_case, 200. * s.samples_per_case * s.cases.size());
    return s;
  }

  std::string fem_key(const dealii::ParameterHandler &prm)
  {
    std::ostringstream s;
    prm.print_parameters(s, dealii::ParameterHandler::OutputStyle::ShortJSON);
    nlohmann::json j = nlohmann::json::parse(s.str());
    j.erase("Calibration");
    j.erase("Validation");
    j.erase("Report");
    return j.dump();
  }
}  // namespace pscreep
