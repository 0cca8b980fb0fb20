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

    void EvolutionParameters::add_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Evolution");
      add_parameter(prm, "Normal force", normal_force, "N", "Constant normal force N on the contact.", Double(0.));
      add_parameter(prm, "Temperature", temperature, "K", "Temperature T (sets K_s, c0, D_m).", Double(0.));
      add_parameter(prm, "Film retardation f_r", retardation_fr, "-",
                    "D = f_r D_m in the film (1: fast diffusion, 1e-3: slow).", Double(0.));
      prm.leave_subsection();

      prm.enter_subsection("Film transport");
      add_parameter(prm, "Newton tolerance", film.newton_tolerance, "-",
                    "Relative residual of eq. 4 at which Newton stops.", Double(0.));
      add_parameter(prm, "Maximum Newton iterations", film.max_newton_iterations, "-",
                    "Damped Newton iterations allowed per film solve.", Integer(1));
      prm.leave_subsection();

      prm.enter_subsection("Time stepping");
      add_parameter(prm, "Maximum increment", max_increment, "-",
                    "Largest local dissolved increment per step, as a fraction of a^2/R.", Double(0.));
      add_parameter(prm, "Error tolerance", error_tolerance, "-",
                    "Local error of backward Euler per step (dt/2 times the change of the local "
                    "dissolution rate), as a fraction of a^2/R.",
                    Double(0.));
      add_parameter(prm, "Initial time step", initial_time_step, "s",
                    "First time step (0: chosen from the increment bound).", Double(0.));
      add_parameter(prm, "Stop Delta u", stop_delta_u, "-",
                    "The run stops when the dissolved convergence Delta u reaches this fraction of R.", Double(0.));
      add_parameter(prm, "Stop contact radius", stop_contact_radius, "-",
                    "The run stops when the contact radius a reaches this fraction of R (at most 0.75: "
                    "the refined zone ends at 0.8 R).",
                    Double(0.));
      add_parameter(prm, "Final time", final_time, "s", "The run stops at this time otherwise.", Double(0.));
      add_parameter(prm, "Maximum number of steps", max_steps, "-",
                    "Accepted steps before the run stops (with a checkpoint; continue with --resume).", Integer(1));
      add_parameter(prm, "Maximum fixed-point iterations", max_fixed_point_iterations, "-",
                    "Elasticity-film coupling iterations per step before the step is retried smaller.", Integer(1));
      add_parameter(prm, "Fixed-point tolerance", fixed_point_tolerance, "-",
                    "Change of the dissolved thickness between coupling iterations, fraction of a^2/R.", Double(0.));
      add_parameter(prm, "Remesh fraction", remesh_fraction, "-",
                    "The grain is re-meshed (refined zone around the new rim) when a exceeds this "
                    "fraction of the refined zone radius.",
                    Double(0.3, 0.9));
      add_parameter(prm, "Checkpoint interval", checkpoint_interval, "-",
                    "Accepted steps between checkpoints (checkpoint.h5 in the output directory).", Integer(1));
      prm.leave_subsection();

      prm.enter_subsection("Output");
      add_parameter(prm, "Profile times", profile_times, "s",
                    "Times at which the profiles sigma_n, c, J and the surface are written (HDF5 + VTU).",
                    List(Double(0.)));
      add_parameter(prm, "Profile Delta u", profile_delta_u, "-",
                    "Delta u / R at which profiles are written (first step reaching it).", List(Double(0.)));
      prm.leave_subsection();
    }

    void EvolutionParameters::validate() const
    {
      geometry.validate();
      material.validate();
      mesh.require_memory_fits();
      profile_times.check("Output/Profile times");
      profile_delta_u.check("Output/Profile Delta u");
      // Profiles are written once per target: a target listed twice has no step of its own.
      for (const auto &[list, name] :
           {std::pair<const NumberList *, const char *>{&profile_times, "Output/Profile times"},
            {&profile_delta_u, "Output/Profile Delta u"}})
        for (std::size_t i = 0; i < list->size(); ++i)
          for (std::size_t k = 0; k < i; ++k)
            if ((*list)[i] == (*list)[k]) throw_out_of_range(name, (*list)[i], "listed once (it appears twice)");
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
      if (!(stop_contact_radius > 0. && stop_contact_radius <= 0.75))
        throw_out_of_range("Time stepping/Stop contact radius", stop_contact_radius, "in (0, 0.75] (fraction of R)");
      require_positive("Time stepping/Final time", final_time, "s");
      require_positive("Time stepping/Fixed-point tolerance", fixed_point_tolerance, "");
    }

    std::vector<std::pair<std::string, std::vector<double> *>> EvolutionSeries::columns()
    {
      return {{"time", &time},
              {"delta_u", &delta_u},
              {"elastic_approach", &elastic_approach},
              {"convergence", &convergence},
              {"contact_radius", &contact_radius},
              {"flat_radius", &flat_radius},
              {"mean_stress", &mean_stress},
              {"delta_u_rate", &delta_u_rate},
              {"fem_rate", &fem_rate},
              {"eq7_rate", &eq7_rate},
              {"rate_ratio", &rate_ratio},
              {"time_step", &time_step},
              {"active_set_iterations", &active_set_iterations},
              {"newton_iterations", &newton_iterations},
              {"fixed_point_iterations", &fixed_point_iterations},
              {"max_driving_force", &max_driving_force},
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
