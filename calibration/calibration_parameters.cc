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

  void declare_calibration_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Calibration");
    declare_entry(prm, "Contact families", "grain-grain", List(dealii::Patterns::Selection("grain-grain|grain-wall")), "-",
                  "Contact families of the matrix: two identical grains, or a grain on an insoluble wall.");
    declare_entry(prm, "Grain radii", "40e-6", List(Double(0.)), "m", "Grain radii R of the matrix.");
    declare_entry(prm, "Forces", "0.5", List(Double(0.)), "N", "Constant normal forces N of the matrix.");
    declare_entry(prm, "Initial flat radii", "0", List(Double(0.)), "m",
                  "Initial flat radii a0 of the matrix (0: start from a Hertz contact).");
    declare_entry(prm, "Temperatures", "873", List(Double(0.)), "K", "Temperatures T of the matrix.");
    declare_entry(prm, "Film retardations", "1, 1e-3", List(Double(0.)), "-", "Film retardation factors f_r of the matrix.");
    declare_entry(prm, "Samples per case", "40", Integer(3), "-",
                  "Fit samples per case, uniform in ln a over the case's evolution (equal weight per case).");
    declare_entry(prm, "Fit transition exponent", "false", Bool(), "-",
                  "Also fit the shape parameter q of the resistance combination (R_d^q + R_f^q)^(1/q).");
    prm.leave_subsection();
    prm.enter_subsection("Report");
    declare_entry(prm, "Delta u levels", "0.01, 0.02, 0.05", List(Double(0.)), "-",
                  "Levels of Delta u / R at which the report gives the time to reach them, FEM and eq. 7.");
    prm.leave_subsection();
    declare_fem_case_parameters(prm);
  }

  namespace
  {
    std::vector<double> positive_list(dealii::ParameterHandler &prm, const std::string &name, const std::string &unit,
                                      bool allow_zero = false)
    {
      const std::vector<double> v = parse_double_list("Calibration/" + name, prm.get(name));
      if (v.empty()) throw InputError("parameter 'Calibration/" + name + "' is empty: give at least one value");
      for (std::size_t i = 0; i < v.size(); ++i)
        for (std::size_t k = 0; k < i; ++k)
          if (v[i] == v[k]) throw_out_of_range("Calibration/" + name, v[i], "listed once (it appears twice)");
      for (double x : v)
        if (allow_zero ? x < 0. : !(x > 0.))
          throw_out_of_range("Calibration/" + name, x, allow_zero ? ">= 0 " + unit : "> 0 " + unit);
      return v;
    }
  }  // namespace

  CalibrationSettings parse_calibration_parameters(dealii::ParameterHandler &prm)
  {
    CalibrationSettings s;
    prm.enter_subsection("Calibration");
    std::vector<ContactFamily> families;
    {
      std::istringstream in(prm.get("Contact families"));
      for (std::string f; std::getline(in, f, ',');)
        {
          f.erase(0, f.find_first_not_of(' '));
          f.erase(f.find_last_not_of(' ') + 1);
          if (f.empty()) continue;
          const ContactFamily family = parse_family("Calibration/Contact families", f);
          if (std::find(families.begin(), families.end(), family) != families.end())
            throw InputError("parameter 'Calibration/Contact families': '" + f + "' is listed twice");
          families.push_back(family);
        }
      if (families.empty()) throw InputError("parameter 'Calibration/Contact families' is empty");
    }
    const auto radii = positive_list(prm, "Grain radii", "m");
    const auto forces = positive_list(prm, "Forces", "N");
    const auto flats = positive_list(prm, "Initial flat radii", "m", true);
    const auto temperatures = positive_list(prm, "Temperatures", "K");
    const auto retardations = positive_list(prm, "Film retardations", "");
    s.samples_per_case = prm.get_integer("Samples per case");
    for (double T : temperatures) require_temperature("Calibration/Temperatures", T);
    for (double fr : retardations) require_retardation("Calibration/Film retardations", fr);
    s.fit.fit_transition_exponent = prm.get_bool("Fit transition exponent");
    prm.leave_subsection();
    for (double R : radii)
      for (double a0 : flats)
        if (!(a0 < R)) throw_out_of_range("Calibration/Initial flat radii", a0, "< the grain radius " + std::to_string(R) + " m");
    prm.enter_subsection("Report");
    s.report_delta_u_fractions = parse_double_list("Report/Delta u levels", prm.get("Delta u levels"));
    prm.leave_subsection();
    for (double f : s.report_delta_u_fractions)
      if (!(f > 0. && f < 1.)) throw_out_of_range("Report/Delta u levels", f, "in (0, 1)");
    s.material.parse_parameters(prm);
    s.cases = case_matrix(families, radii, forces, flats, temperatures, retardations);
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
    j.erase("Report");
    return j.dump();
  }
}  // namespace pscreep
