#include "calibration_parameters.h"

#include "fem_case_runner.h"
#include "sweep.h"

#include "../common/contact_family.h"
#include "../common/digby.h"

#include "../common/input_error.h"
#include "../common/physical_ranges.h"
#include "../common/parameters.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pscreep::calibration
{
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::List;

  namespace
  {
    // The six lists of a case matrix; `validation`: a list left empty takes the Calibration
    // section's list (the Validation section, whose defaults are empty).
    void add_matrix_lists(dealii::ParameterHandler &prm, CaseMatrixLists &m, bool validation)
    {
      const std::string of =
        validation ? " of the held-out validation cases (empty: those of Calibration)" : " of the matrix";
      add_parameter(prm, "Contact families", m.families, "-",
                    "Contact families" + of + ": two identical grains, or a grain on an insoluble wall.",
                    List(dealii::Patterns::Selection("grain-grain|grain-wall")));
      add_parameter(prm, "Grain radii", m.radii, "m", "Grain radii R" + of + ".", List(Double(0.)));
      add_parameter(prm, "Forces", m.forces, "N", "Constant normal forces N" + of + ".", List(Double(0.)));
      add_parameter(prm, "Initial flat radii", m.flats, "m",
                    "Initial flat radii a0" + of +
                      " (0: start from a Hertz contact; this list and Initial flat "
                      "fractions both empty: a Hertz start" +
                      (validation ? ", or Calibration's flats" : "") + ").",
                    List(Double(0.)));
      add_parameter(
        prm, "Initial flat fractions", m.flat_fractions, "-",
        "Instead of Initial flat radii: the initial flats" + of +
          " as fractions a0 / a_Hertz of the Hertz radius at the case's N and R (Digby's law with a0 = 0 "
          "for the contact family), e.g. 0, 0.5: a Hertz start and a flat prepared to half the Hertz radius.",
        List(Double(0.)));
      add_parameter(prm, "Temperatures", m.temperatures, "K", "Temperatures T" + of + ".", List(Double(0.)));
      add_parameter(prm, "Film retardations", m.retardations, "-", "Film retardation factors f_r" + of + ".",
                    List(Double(0.)));
    }

    struct MatrixLists
    {
      std::vector<ContactFamily> families;
      std::vector<double> radii, forces, flats, temperatures, retardations;
      bool flats_are_fractions = false;  // flats: a0 / a_Hertz, else a0 in m
      bool empty() const
      {
        return families.empty() && radii.empty() && forces.empty() && flats.empty() && temperatures.empty() &&
               retardations.empty();
      }
      std::string flat_list_name() const
      {
        return flats_are_fractions ? "Initial flat fractions" : "Initial flat radii";
      }
      std::vector<unsigned int> n_levels() const
      {
        return {unsigned(families.size()), unsigned(radii.size()),        unsigned(forces.size()),
                unsigned(flats.size()),    unsigned(temperatures.size()), unsigned(retardations.size())};
      }
    };

    std::vector<double> positive_list(const NumberList &list, const std::string &section, const std::string &name,
                                      const std::string &unit, bool allow_zero = false)
    {
      const std::string full = section + "/" + name;
      list.check(full);
      const std::vector<double> &v = list.values;
      for (std::size_t i = 0; i < v.size(); ++i)
        for (std::size_t k = 0; k < i; ++k)
          if (v[i] == v[k]) throw_out_of_range(full, v[i], "listed once (it appears twice)");
      for (double x : v)
        if (allow_zero ? x < 0. : !(x > 0.)) throw_out_of_range(full, x, allow_zero ? ">= 0 " + unit : "> 0 " + unit);
      return v;
    }

    std::vector<ContactFamily> family_list(const std::string &text, const std::string &section)
    {
      std::vector<ContactFamily> families;
      if (trim(text).empty()) return families;
      for (const std::string &f : split_list(text))
        {
          if (f.empty())
            throw InputError("parameter '" + section + "/Contact families': empty item in the list '" + text + "'");
          const ContactFamily family = parse_family(section + "/Contact families", f);
          if (std::find(families.begin(), families.end(), family) != families.end())
            throw InputError("parameter '" + section + "/Contact families': '" + f + "' is listed twice");
          families.push_back(family);
        }
      return families;
    }

    // The lists of section `section` (possibly empty), checked.
    MatrixLists read_matrix_lists(const CaseMatrixLists &lists, const std::string &section)
    {
      MatrixLists m;
      m.families = family_list(lists.families, section);
      m.radii = positive_list(lists.radii, section, "Grain radii", "m");
      m.forces = positive_list(lists.forces, section, "Forces", "N");
      m.flats = positive_list(lists.flats, section, "Initial flat radii", "m", true);
      const std::vector<double> fractions =
        positive_list(lists.flat_fractions, section, "Initial flat fractions", "", true);
      if (!m.flats.empty() && !fractions.empty())
        throw InputError("parameters '" + section + "/Initial flat radii' and '" + section +
                         "/Initial flat fractions' are both set: give the initial flats either in m or as fractions "
                         "of the Hertz radius, and leave the other list empty");
      if (!fractions.empty()) m.flats = fractions, m.flats_are_fractions = true;
      m.temperatures = positive_list(lists.temperatures, section, "Temperatures", "K");
      m.retardations = positive_list(lists.retardations, section, "Film retardations", "");
      for (double r : m.radii) require_grain_radius(section + "/Grain radii", r);
      for (double T : m.temperatures) require_temperature(section + "/Temperatures", T);
      for (double fr : m.retardations) require_retardation(section + "/Film retardations", fr);
      return m;
    }

    // The Hertz radius of the case's family at N and R (Digby with a0 = 0), m.
    double hertz_radius(ContactFamily family, double R, double N, const Material &material)
    {
      const FamilyContact contact = FamilyContact::identical_grains(family, R);
      return digby::state_from_force(contact.contact_modulus(material), contact.equivalent_radius(), 0., N).radius;
    }

    // The case of one combination of the levels (family, R, N, flat, T, f_r), its flat in m.
    CalibrationCase case_at(const MatrixLists &m, const LevelCombination &l, const Material &material)
    {
      CalibrationCase c;
      Eq7TrajectoryCase &k = c.conditions;
      k.family = m.families[l[0]];
      k.grain_radius = m.radii[l[1]];
      k.force = m.forces[l[2]];
      k.initial_flat_radius = m.flats[l[3]];
      if (m.flats_are_fractions) k.initial_flat_radius *= hertz_radius(k.family, k.grain_radius, k.force, material);
      k.temperature = m.temperatures[l[4]];
      k.film_retardation = m.retardations[l[5]];
      return c;
    }

    template <typename T>
    void require_listed(const std::vector<T> &v, const std::string &section, const std::string &name)
    {
      if (v.empty()) throw InputError("parameter '" + section + "/" + name + "' is empty: give at least one value");
    }

    void require_complete(const MatrixLists &calibration)
    {
      const std::string c = "Calibration";
      require_listed(calibration.families, c, "Contact families");
      require_listed(calibration.radii, c, "Grain radii");
      require_listed(calibration.forces, c, "Forces");
      require_listed(calibration.temperatures, c, "Temperatures");
      require_listed(calibration.retardations, c, "Film retardations");
    }

    // The cases of the design over the lists; each flat smaller than its grain.
    std::vector<CalibrationCase> cases_of(const MatrixLists &m, MatrixDesign design, const Material &material,
                                          const std::string &section)
    {
      const auto cost = [&](const LevelCombination &l) { return expected_case_cost(case_at(m, l, material)); };
      std::vector<CalibrationCase> cases;
      for (const LevelCombination &l : design_combinations(design, m.n_levels(), cost, "Calibration/Design"))
        {
          cases.push_back(case_at(m, l, material));
          const Eq7TrajectoryCase &k = cases.back().conditions;
          if (!(k.initial_flat_radius < k.grain_radius))
            throw_out_of_range(section + "/" + m.flat_list_name(), m.flats[l[3]],
                               "giving a0 < the grain radius " + std::to_string(k.grain_radius) +
                                 " m (a0 = " + std::to_string(k.initial_flat_radius) + " m)");
        }
      return cases;
    }

    // The held-out cases: the Validation lists, an empty one taking Calibration's; none if all
    // are empty. Each must differ from every fitted case.
    std::vector<CalibrationCase> validation_cases(MatrixLists validation, const MatrixLists &calibration,
                                                  const std::vector<CalibrationCase> &fitted, MatrixDesign design,
                                                  const Material &material)
    {
      if (validation.empty()) return {};
      auto inherit = [](auto &v, const auto &from) {
        if (v.empty()) v = from;
      };
      inherit(validation.families, calibration.families);
      inherit(validation.radii, calibration.radii);
      inherit(validation.forces, calibration.forces);
      if (validation.flats.empty())
        validation.flats = calibration.flats, validation.flats_are_fractions = calibration.flats_are_fractions;
      inherit(validation.temperatures, calibration.temperatures);
      inherit(validation.retardations, calibration.retardations);
      const std::vector<CalibrationCase> held_out = cases_of(validation, design, material, "Validation");
      for (const CalibrationCase &v : held_out)
        for (const CalibrationCase &k : fitted)
          if (v.id() == k.id())
            throw InputError("validation case " + v.id() +
                             " is also in the calibration matrix: a held-out case must differ from every fitted one");
      return held_out;
    }
  }  // namespace

  std::vector<CalibrationCase> CalibrationParameters::all_cases() const
  {
    std::vector<CalibrationCase> all = cases;
    all.insert(all.end(), validation_cases.begin(), validation_cases.end());
    return all;
  }

  void CalibrationInput::add_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Calibration");
    add_matrix_lists(prm, calibration, false);
    add_parameter(prm, "Design", design,
                  {{"full factorial", MatrixDesign::full_factorial}, {"pairwise", MatrixDesign::pairwise}}, "-",
                  "Which combinations of the lists are run, here and in section Validation: full factorial (the "
                  "Cartesian product) or pairwise (every pair of levels of every two lists in at least one case, "
                  "chosen greedily by expected cost, so that the expensive levels meet only where a pair needs it).");
    add_parameter(prm, "Samples per case", samples_per_case, "-",
                  "Fit samples per case (equal weight per case): convergence levels uniform in ln from 1% of the "
                  "case's final centre convergence to the final one (objective convergence time), or radii "
                  "uniform in ln a over the evolution (objective dissolution rate).",
                  Integer(3));
    add_parameter(prm, "Fit objective", objective,
                  {{"convergence time", Eq7FitParameters::Objective::convergence_time},
                   {"dissolution rate", Eq7FitParameters::Objective::dissolution_rate}},
                  "-",
                  "convergence time: the FEM's time to reach each centre-convergence level against the "
                  "aggregate's one-contact model (rate law + Digby + cap geometry) integrated from the same "
                  "state; dissolution rate: the FEM's d(Delta u)/dt at its own contact radius.");
    add_parameter(prm, "Level spacing", level_spacing, "-",
                  "Objective convergence time: the levels from 1% of a case's final convergence to the final one, "
                  "uniform in c (linear: the mature contact, where aggregate strains of several % live, dominates) "
                  "or in ln c (logarithmic: every factor of growth weighs the same, the young contact as much as "
                  "the mature one).",
                  dealii::Patterns::Selection("linear|logarithmic"));
    add_parameter(prm, "Fit transition exponent", fit_transition_exponent, "-",
                  "Also fit the shape parameter q of the resistance combination (R_d^q + R_f^q)^(1/q).");
    std::string laws;
    for (const auto &entry : RateLawRegistry::instance().entries()) laws += (laws.empty() ? "" : "|") + entry.first;
    add_parameter(prm, "Rate law", rate_law, "-",
                  "Objective convergence time: the form fitted (a Rate law/Model), from its default coefficients: "
                  "eq7 (Alpha, Beta) or eq7 stress shape (Alpha, Beta, Hertz shape factor).",
                  dealii::Patterns::Selection(laws));
    add_parameter(prm, "Fit flat fraction", fit_flat_fraction, "-",
                  "Objective convergence time with Flat geometry/Model = effective flat: also fit its Flat fraction "
                  "phi (from the value of that section), with alpha and beta.");
    prm.leave_subsection();
    prm.enter_subsection("Validation");
    add_matrix_lists(prm, validation, true);
    prm.leave_subsection();
    prm.enter_subsection("Report");
    add_parameter(prm, "Convergence levels", report_levels, "-",
                  "Levels of the total centre convergence / R at which the report gives the time to reach "
                  "them, FEM and laws.",
                  List(Double(0.)));
    add_parameter(prm, "Compared laws", compared_laws, "-",
                  "Laws the report compares on the same cases besides eq. 7 with its default coefficients and the "
                  "calibrated law: each a form to fit by the same fit, a Rate law/Model optionally 'with' a Flat "
                  "geometry/Model (its parameters from section Flat geometry; without: the run's geometry), e.g. "
                  "'eq7 with effective flat, eq7 stress shape with effective flat' (each law file written to "
                  "<report>/compared_laws/), or a calibrated law file (*.json) evaluated as it is, with its geometry.",
                  List(dealii::Patterns::Anything()));
    prm.leave_subsection();
    aggregate_check.add_parameters(prm);
    geometry.add_parameters(prm);
    add_fem_case_parameters(prm, fem);
  }

  CalibrationParameters CalibrationInput::settings() const
  {
    CalibrationParameters s;
    MatrixLists matrix = read_matrix_lists(calibration, "Calibration");
    if (matrix.flats.empty()) matrix.flats = {0.};  // a Hertz start
    require_complete(matrix);
    fem.material.validate();
    s.samples_per_case = samples_per_case;
    s.fit.objective = objective;
    s.fit.fit_transition_exponent = fit_transition_exponent;
    s.fit.logarithmic_levels = level_spacing == "logarithmic";
    s.cases = cases_of(matrix, design, fem.material, "Calibration");
    s.validation_cases =
      validation_cases(read_matrix_lists(validation, "Validation"), matrix, s.cases, design, fem.material);

    report_levels.check("Report/Convergence levels");
    s.report_convergence_fractions = report_levels.values;
    for (double f : s.report_convergence_fractions)
      if (!(f > 0. && f < 1.)) throw_out_of_range("Report/Convergence levels", f, "in (0, 1)");
    s.material = fem.material;
    s.geometry = create_flat_geometry(geometry);
    if (rate_law != laws::Eq7RateLaw::registered_name)
      {
        if (s.fit.objective != Eq7FitParameters::Objective::convergence_time)
          throw InputError("parameter 'Calibration/Rate law' = '" + rate_law +
                           "' needs 'Calibration/Fit objective' = 'convergence time'");
        s.fit.law = rate_law_from_json({{"model", rate_law}}, "parameter 'Calibration/Rate law'");
      }
    s.compared_laws = compared_law_settings(compared_laws, geometry);
    for (const ComparedLawSetting &c : s.compared_laws)
      if (c.law_file.empty() && c.law && s.fit.objective != Eq7FitParameters::Objective::convergence_time)
        throw InputError("parameter 'Report/Compared laws': fitting '" + c.entry +
                         "' needs 'Calibration/Fit objective' = 'convergence time'");
    if (fit_flat_fraction)
      {
        const double phi = flat_geometry_parameter(*s.geometry, "Flat fraction");
        if (std::isnan(phi) || s.fit.objective != Eq7FitParameters::Objective::convergence_time)
          throw InputError("parameter 'Calibration/Fit flat fraction' = true needs a 'Flat geometry/Model' with a "
                           "Flat fraction (effective flat) and 'Calibration/Fit objective' = 'convergence time'");
        s.fit.fit_flat_fraction = true;
        s.fit.flat_fraction_start = phi;
      }
    aggregate_check.validate();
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
    j.erase("Aggregate check");
    j.erase("Flat geometry");  // the one-contact model only
    // The dissolved-surface mesh, when off, computes what cases cached before it existed did.
    if (j.contains("Mesh") && j["Mesh"].value("Follow dissolved surface", "false") == "false")
      {
        j["Mesh"].erase("Follow dissolved surface");
        j["Mesh"].erase("Surface update");
      }
    return j.dump();
  }
}  // namespace pscreep::calibration
