#include "fem_case_runner.h"

#include "../common/input_error.h"
#include "../common/parameters.h"
#include "../contact_fem/contact_evolution.h"

#include <array>
#include <sstream>

namespace pscreep::calibration
{
  namespace
  {
    using contact_fem::EvolutionParameters;

    // The entries each case sets from the matrix: a value other than the default in the file
    // would be silently ignored, so it is an error that points to the Calibration section.
    const std::vector<std::array<std::string, 3>> case_entries = {
      {{"Contact geometry", "Grain radius", "Calibration/Grain radii"}},
      {{"Contact geometry", "Contact family", "Calibration/Contact families"}},
      {{"Contact geometry", "Initial flat radius", "Calibration/Initial flat radii"}},
      {{"Evolution", "Normal force", "Calibration/Forces"}},
      {{"Evolution", "Temperature", "Calibration/Temperatures"}},
      {{"Evolution", "Film retardation f_r", "Calibration/Film retardations"}}};

    std::string describe(const EvolutionParameters &p)
    {
      std::ostringstream s;
      s << "contact FEM: mesh global refinements " << p.mesh.global_refinements << ", "
        << p.mesh.elements_per_contact_radius << " elements per contact radius, grading " << p.mesh.grading
        << "; time stepping max increment " << p.max_increment << " a^2/R, error tolerance " << p.error_tolerance
        << " a^2/R, stop at Delta u = " << p.stop_delta_u << " R";
      if (p.stop_contact_radius < 0.75) s << " or a = " << p.stop_contact_radius << " R";
      if (p.final_time < 1e16) s << " or t = " << p.final_time << " s";
      return s.str();
    }

    // The contact-FEM parameters of one case of the matrix, validated (InputError naming the case).
    EvolutionParameters case_parameters(const EvolutionParameters &base, const CalibrationCase &c)
    {
      EvolutionParameters p = base;
      const Eq7TrajectoryCase &k = c.conditions;
      p.geometry.family = k.family;
      p.geometry.grain_radius = k.grain_radius;
      p.geometry.initial_flat_radius = k.initial_flat_radius;
      p.normal_force = k.force;
      p.temperature = k.temperature;
      p.retardation_fr = k.film_retardation;
      p.profile_times = {};
      p.profile_delta_u = {};
      try
        {
          p.geometry.validate();
          p.validate();
        }
      catch (const InputError &e)
        {
          throw InputError("calibration case " + c.id() + ": " + e.what());
        }
      return p;
    }
  }  // namespace

  void add_fem_case_parameters(dealii::ParameterHandler &prm, EvolutionParameters &base)
  {
    base.geometry.add_parameters(prm);
    base.mesh.add_parameters(prm);
    contact_fem::add_contact_solver_parameters(prm, base.contact_solver);
    base.add_parameters(prm);
    base.material.add_parameters(prm);
  }

  CaseRunner make_fem_case_runner(dealii::ParameterHandler &prm, const EvolutionParameters &base,
                                  const std::vector<CalibrationCase> &cases)
  {
    {
      EvolutionParameters default_base;
      dealii::ParameterHandler defaults;
      add_fem_case_parameters(defaults, default_base);
      for (const auto &[section, name, instead] : case_entries)
        {
          prm.enter_subsection(section);
          defaults.enter_subsection(section);
          const std::string value = prm.get(name), default_value = defaults.get(name);
          prm.leave_subsection();
          defaults.leave_subsection();
          if (value != default_value)
            throw InputError("parameter '" + section + "/" + name + "' = " + value +
                             " is set by the calibration matrix for every case: use '" + instead + "' instead");
        }
    }
    base.validate();
    const std::string description = describe(base);
    for (const CalibrationCase &c : cases) case_parameters(base, c);  // every case valid before any runs

    return [base, description](const CalibrationCase &c) {
      const EvolutionParameters p = case_parameters(base, c);
      const Eq7TrajectoryCase &k = c.conditions;
      const contact_fem::EvolutionResult r = contact_fem::run_contact_evolution(p);
      // A case ends at its stop Delta u, its stop contact radius or the final time (the longest
      // time an aggregate run lasts); the step limit cuts it short.
      if (r.stop_reason == "maximum number of steps")
        throw ConvergenceError("case " + c.id() +
                               " stopped by the step limit before its stop Delta u, contact "
                               "radius or final time; raise 'Time stepping/Maximum number of steps'");
      ContactRunSeries s;
      s.time = r.series.time;
      s.delta_u = r.series.delta_u;
      s.contact_radius = r.series.contact_radius;
      s.flat_radius = r.series.flat_radius;
      s.elastic_approach = r.series.elastic_approach;
      s.dissolution_rate = rate_of_change(s.time, s.delta_u);
      s.mean_dissolution_rate = r.series.fem_rate;
      s.force = k.force;
      s.fem_description = description;
      return s;
    };
  }
}  // namespace pscreep::calibration
