#include "contact_evolution.h"

#include "../common/input_error.h"
#include "../common/parameters.h"
#include "../common/physical_ranges.h"

#include <deal.II/base/parameter_handler.h>

namespace pscreep
{
  namespace contact_fem
  {
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;
    using dealii::Patterns::List;

    void EvolutionParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      const EvolutionParameters d;
      prm.enter_subsection("Evolution");
      declare_entry(prm, "Normal force", d.normal_force, Double(0.), "N", "Constant normal force N on the contact.");
      declare_entry(prm, "Temperature", d.temperature, Double(0.), "K", "Temperature T (sets K_s, c0, D_m).");
      declare_entry(prm, "Film retardation f_r", d.retardation_fr, Double(0.), "-",
                    "D = f_r D_m in the film (1: fast diffusion, 1e-3: slow).");
      prm.leave_subsection();

      prm.enter_subsection("Film transport");
      declare_entry(prm, "Newton tolerance", d.film.newton_tolerance, Double(0.), "-",
                    "Relative residual of eq. 4 at which Newton stops.");
      declare_entry(prm, "Maximum Newton iterations", std::to_string(d.film.max_newton_iterations), Integer(1), "-",
                    "Damped Newton iterations allowed per film solve.");
      prm.leave_subsection();

      prm.enter_subsection("Time stepping");
      declare_entry(prm, "Maximum increment", d.max_increment, Double(0.), "-",
                    "Largest local dissolved increment per step, as a fraction of a^2/R.");
      declare_entry(prm, "Error tolerance", d.error_tolerance, Double(0.), "-",
                    "Local error of backward Euler per step (dt/2 times the change of the local "
                    "dissolution rate), as a fraction of a^2/R.");
      declare_entry(prm, "Initial time step", d.initial_time_step, Double(0.), "s",
                    "First time step (0: chosen from the increment bound).");
      declare_entry(prm, "Stop Delta u", d.stop_delta_u, Double(0.), "-",
                    "The run stops when the dissolved convergence Delta u reaches this fraction of R.");
      declare_entry(prm, "Final time", d.final_time, Double(0.), "s", "The run stops at this time otherwise.");
      declare_entry(prm, "Maximum number of steps", std::to_string(d.max_steps), Integer(1), "-",
                    "Accepted steps before the run stops (with a checkpoint; continue with --resume).");
      declare_entry(prm, "Maximum fixed-point iterations", std::to_string(d.max_fixed_point_iterations), Integer(1), "-",
                    "Elasticity-film coupling iterations per step before the step is retried smaller.");
      declare_entry(prm, "Fixed-point tolerance", d.fixed_point_tolerance, Double(0.), "-",
                    "Change of the dissolved thickness between coupling iterations, fraction of a^2/R.");
      declare_entry(prm, "Remesh fraction", d.remesh_fraction, Double(0.3, 0.9), "-",
                    "The grain is re-meshed (refined zone around the new rim) when a exceeds this "
                    "fraction of the refined zone radius.");
      declare_entry(prm, "Checkpoint interval", std::to_string(d.checkpoint_interval), Integer(1), "-",
                    "Accepted steps between checkpoints (checkpoint.h5 in the output directory).");
      prm.leave_subsection();

      prm.enter_subsection("Output");
      declare_entry(prm, "Profile times", "", List(Double(0.)), "s",
                    "Times at which the profiles sigma_n, c, J and the surface are written (HDF5 + VTU).");
      declare_entry(prm, "Profile Delta u", "0, 0.01, 0.03, 0.1", List(Double(0.)), "-",
                    "Delta u / R at which profiles are written (first step reaching it).");
      prm.leave_subsection();
    }

    void EvolutionParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Evolution");
      normal_force = prm.get_double("Normal force");
      temperature = prm.get_double("Temperature");
      retardation_fr = prm.get_double("Film retardation f_r");
      prm.leave_subsection();
      prm.enter_subsection("Film transport");
      film.newton_tolerance = prm.get_double("Newton tolerance");
      film.max_newton_iterations = prm.get_integer("Maximum Newton iterations");
      prm.leave_subsection();
      prm.enter_subsection("Time stepping");
      max_increment = prm.get_double("Maximum increment");
      error_tolerance = prm.get_double("Error tolerance");
      initial_time_step = prm.get_double("Initial time step");
      stop_delta_u = prm.get_double("Stop Delta u");
      final_time = prm.get_double("Final time");
      max_steps = prm.get_integer("Maximum number of steps");
      max_fixed_point_iterations = prm.get_integer("Maximum fixed-point iterations");
      fixed_point_tolerance = prm.get_double("Fixed-point tolerance");
      remesh_fraction = prm.get_double("Remesh fraction");
      checkpoint_interval = prm.get_integer("Checkpoint interval");
      prm.leave_subsection();
      prm.enter_subsection("Output");
      profile_times = parse_double_list("Output/Profile times", prm.get("Profile times"));
      profile_delta_u = parse_double_list("Output/Profile Delta u", prm.get("Profile Delta u"));
      prm.leave_subsection();
      validate();
    }

    void EvolutionParameters::validate() const
    {
      geometry.validate();
      material.validate();
      require_positive("Evolution/Normal force", normal_force, "N");
      require_temperature("Evolution/Temperature", temperature);
      require_retardation("Evolution/Film retardation f_r", retardation_fr);
      const double a = digby_from_force(geometry, material, normal_force).radius;
      if (!(a <= 0.5 * geometry.grain_radius))
        throw_out_of_range("Evolution/Normal force", normal_force,
                           "smaller: it gives an initial contact radius " + std::to_string(a) +
                             " m > 0.5 R, outside small-strain contact theory");
      require_positive("Film transport/Newton tolerance", film.newton_tolerance, "");
      require_count("Film transport/Maximum Newton iterations", film.max_newton_iterations, 1000);
      require_count("Time stepping/Maximum fixed-point iterations", max_fixed_point_iterations, 1000);
      if (!(max_increment > 0. && max_increment <= 0.05))
        throw_out_of_range("Time stepping/Maximum increment", max_increment, "in (0, 0.05] (fraction of a^2/R)");
      if (!(error_tolerance > 0. && error_tolerance <= 0.05))
        throw_out_of_range("Time stepping/Error tolerance", error_tolerance, "in (0, 0.05] (fraction of a^2/R)");
      if (!(stop_delta_u > 0. && stop_delta_u <= 0.5))
        throw_out_of_range("Time stepping/Stop Delta u", stop_delta_u, "in (0, 0.5] (fraction of R)");
      require_positive("Time stepping/Final time", final_time, "s");
      require_positive("Time stepping/Fixed-point tolerance", fixed_point_tolerance, "");
    }

    std::vector<std::pair<std::string, std::vector<double> *>> EvolutionSeries::columns()
    {
      return {{"time", &time}, {"delta_u", &delta_u}, {"elastic_approach", &elastic_approach},
              {"convergence", &convergence}, {"contact_radius", &contact_radius}, {"flat_radius", &flat_radius},
              {"mean_stress", &mean_stress}, {"delta_u_rate", &delta_u_rate}, {"fem_rate", &fem_rate},
              {"eq7_rate", &eq7_rate}, {"rate_ratio", &rate_ratio}, {"time_step", &time_step},
              {"active_set_iterations", &active_set_iterations}, {"newton_iterations", &newton_iterations},
              {"fixed_point_iterations", &fixed_point_iterations}, {"max_driving_force", &max_driving_force},
              {"contact_nodes", &contact_nodes}};
    }

    std::string EvolutionSeries::units(const std::string &name)
    {
      if (name == "time" || name == "time_step") return "s";
      if (name == "mean_stress") return "Pa";
      if (name == "delta_u_rate" || name == "fem_rate" || name == "eq7_rate") return "m/s";
      if (name == "rate_ratio" || name == "max_driving_force" || name.find("iterations") != std::string::npos ||
          name == "contact_nodes")
        return "1";
      return "m";
    }
  }  // namespace contact_fem
}  // namespace pscreep
