#include "chain_command.h"

#include "chain_creep.h"

#include "../common/input_error.h"
#include "../common/parameters.h"
#include "../common/physical_ranges.h"
#include "../common/progress.h"
#include "../common/run_directory.h"

#include <iostream>

namespace pscreep
{
  namespace
  {
    using dealii::ParameterHandler;
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;
    using dealii::Patterns::Selection;

    nlohmann::json family_json(const FamilySeries &f)
    {
      return {{"a", f.a.back()}, {"a0", f.a0.back()}, {"N", f.N.back()},
              {"delta_u", f.delta_u.back()}, {"rate", f.rate.back()}};
    }

    void write_family(HDF5File &h5, const std::string &group, const FamilySeries &f)
    {
      h5.write(group + "/a", f.a, "m");
      h5.write(group + "/a0", f.a0, "m");
      h5.write(group + "/N", f.N, "N");
      h5.write(group + "/delta_u", f.delta_u, "m");
      h5.write(group + "/rate", f.rate, "m/s");
    }

    class ChainCommand : public Command
    {
    public:
      std::string name() const override { return "chain"; }
      std::string summary() const override
      {
        return "pressure-solution creep of a 1-D chain of grains between two walls";
      }

      void declare_parameters(ParameterHandler &prm) const override
      {
        prm.enter_subsection("Chain");
        declare_entry(prm, "Number of grains", "10", Integer(1), "-", "Identical spheres in the chain.");
        declare_entry(prm, "Grain radius", 40e-6, Double(0.), "m", "Radius r of every sphere.");
        declare_entry(prm, "Initial grain-grain flat radius", 2.5e-6, Double(0.), "m",
                      "a0 of the grain-grain contacts at t = 0 (sets h0 by the cap geometry).");
        declare_entry(prm, "Initial grain-wall flat radius", 9.4e-6, Double(0.), "m",
                      "a0 of the two grain-wall contacts at t = 0.");
        declare_entry(prm, "Loading mode", "oedometric", Selection("oedometric|isostatic"), "-",
                      "oedometric: constant wall force N = 4 r^2 p; isostatic (fixed packing): "
                      "N = 4 r^2 (1 - eps)^2 p.");
        prm.leave_subsection();

        prm.enter_subsection("Conditions");
        declare_entry(prm, "Temperature", 873., Double(0.), "K", "Temperature T.");
        declare_entry(prm, "Pressure", 80e6, Double(0.), "Pa",
                      "Effective pressure p (p_x in oedometric mode, p_c in isostatic mode).");
        declare_entry(prm, "Film retardation f_r", 1., Double(0.), "-",
                      "Retardation factor of diffusion in the film, D = f_r D_m (1: fast, 1e-3: slow).");
        prm.leave_subsection();

        prm.enter_subsection("Time stepping");
        declare_entry(prm, "Relative tolerance", 1e-5, Double(0.), "-",
                      "Local error tolerance of the embedded Bogacki-Shampine 3(2) pair on every Delta u.");
        declare_entry(prm, "Absolute tolerance", 1e-12, Double(0.), "m",
                      "Error floor on Delta u where Delta u is still ~0 (first steps).");
        declare_entry(prm, "Stop strain", 0.14, Double(0., 1.), "-", "The run stops when the strain reaches this value.");
        declare_entry(prm, "Report strains", "0.01, 0.02, 0.05, 0.1, 0.14", dealii::Patterns::List(Double(0., 1.)), "-",
                      "Strains at which summary.json reports the time (time_at_strain).");
        declare_entry(prm, "Final time", 1e18, Double(0.), "s", "The run stops at this time if the stop strain is not reached.");
        declare_entry(prm, "Maximum number of steps", "1000000", Integer(1), "-", "Upper bound on accepted time steps.");
        prm.leave_subsection();

        declare_rate_law_parameters(prm);
        declare_contact_law_parameters(prm);
        Material::declare_parameters(prm);
      }

      int run(ParameterHandler &prm, const CommandOptions &options) const override
      {
        // 1. Read and validate everything before the output directory is touched.
        ChainSetup setup;
        prm.enter_subsection("Chain");
        setup.n_grains = prm.get_integer("Number of grains");
        setup.radius = prm.get_double("Grain radius");
        setup.initial_flat_grain_grain = prm.get_double("Initial grain-grain flat radius");
        setup.initial_flat_grain_wall = prm.get_double("Initial grain-wall flat radius");
        setup.loading = prm.get("Loading mode") == "isostatic" ? ChainLoading::isostatic
                                                                : ChainLoading::oedometric;
        prm.leave_subsection();

        prm.enter_subsection("Conditions");
        const double T = prm.get_double("Temperature");
        setup.pressure = prm.get_double("Pressure");
        const double fr = prm.get_double("Film retardation f_r");
        prm.leave_subsection();
        require_temperature("Conditions/Temperature", T);
        require_pressure("Conditions/Pressure", setup.pressure);
        require_retardation("Conditions/Film retardation f_r", fr);
        // State, stages and equilibrium of the integrator: about 40 doubles per grain.
        require_memory("Chain/Number of grains", setup.n_grains, 320. * setup.n_grains);

        ChainRunSettings run;
        prm.enter_subsection("Time stepping");
        run.integrator.relative_tolerance = prm.get_double("Relative tolerance");
        run.integrator.absolute_tolerance = prm.get_double("Absolute tolerance");
        run.stop_strain = prm.get_double("Stop strain");
        run.report_strains = parse_double_list("Time stepping/Report strains", prm.get("Report strains"));
        run.final_time = prm.get_double("Final time");
        run.max_steps = prm.get_integer("Maximum number of steps");
        prm.leave_subsection();
        require_positive("Time stepping/Relative tolerance", run.integrator.relative_tolerance, "");
        require_positive("Time stepping/Absolute tolerance", run.integrator.absolute_tolerance, "m");
        require_positive("Time stepping/Final time", run.final_time, "s");
        if (!(run.stop_strain > 0. && run.stop_strain < 1.))
          throw_out_of_range("Time stepping/Stop strain", run.stop_strain, "in (0, 1)");

        const auto law = create_rate_law(prm);
        const auto contact_law = create_contact_law(prm);
        Material material;
        material.parse_parameters(prm);
        const GrainChain chain(setup, material, *contact_law);
        const ContactKinetics kinetics = material.kinetics(T, fr);
        const auto conditions_outside = check_rate_law_validity(*law, T, fr, setup.radius);

        // 2. Run.
        if (options.check_only) return 0;
        RunDirectory out(options.output_directory, name());
        out.write_parameters(prm);
        std::cerr << "pscreep chain: " << setup.n_grains << " grains, "
                  << (setup.loading == ChainLoading::isostatic ? "isostatic" : "oedometric")
                  << ", T = " << T << " K, p = " << setup.pressure << " Pa, f_r = " << fr << "; "
                  << law->description() << "\n";
        ProgressReporter progress("chain");
        const ChainResult r = run_chain_creep(chain, kinetics, *law, run, &progress);
        if (r.stop_reason != "stop strain")
          std::cerr << "pscreep chain: warning: stopped by " << r.stop_reason << " at strain "
                    << r.strain.back() << " before the stop strain " << run.stop_strain << "\n";

        // 3. Outputs.
        out.write_results([&](HDF5File &h5) {
          h5.write("/time_series/time", r.time, "s");
          h5.write("/time_series/strain", r.strain, "1");
          h5.write("/time_series/time_step", r.time_step, "s");
          if (setup.n_grains > 1) write_family(h5, "/time_series/grain_grain", r.grain_grain);
          write_family(h5, "/time_series/grain_wall", r.grain_wall);
          h5.write_attribute("/", "rate_law", law->description());
          h5.write_attribute("/", "contact_law", contact_law->description());
        });

        nlohmann::json summary;
        nlohmann::json tas = nlohmann::json::object();
        for (double e : run.report_strains)
          {
            const auto it = r.time_at_strain.find(e);
            tas[format_number(e)] = it == r.time_at_strain.end() ? nlohmann::json(nullptr)
                                                              : nlohmann::json(it->second);
          }
        summary["time_at_strain"] = tas;
        summary["final_strain"] = r.strain.back();
        summary["final_time"] = r.time.back();
        summary["stop_reason"] = r.stop_reason;
        if (setup.n_grains > 1) summary["final_grain_grain"] = family_json(r.grain_grain);
        summary["final_grain_wall"] = family_json(r.grain_wall);
        summary["initial_wall_distance"] = chain.initial_wall_distance();
        summary["rate_law"] = law->description();
        summary["contact_law"] = contact_law->description();
        {
          // Recorded states whose contacts left the calibrated ranges of a and mean stress.
          std::size_t outside = 0;
          for (const FamilySeries *f : {&r.grain_grain, &r.grain_wall})
            for (std::size_t i = 0; i < f->a.size(); ++i)
              outside += law->validity.contact_outside(f->N[i], f->a[i]);
          summary["rate_law_validity"] = {{"ranges_known", law->validity.known},
                                          {"conditions_outside", conditions_outside},
                                          {"recorded_contact_states_outside", outside}};
          if (outside > 0)
            std::cerr << "pscreep chain: warning: " << outside
                      << " recorded contact states lie outside the calibrated ranges of a or mean stress\n";
        }
        summary["steps"] = r.steps;
        summary["rejected_steps"] = r.rejected_steps;
        summary["units"] = {{"time", "s"}, {"a", "m"}, {"a0", "m"}, {"N", "N"},
                            {"delta_u", "m"}, {"rate", "m/s"}, {"strain", "1"}};
        out.write_summary(summary);
        std::cerr << "pscreep chain: " << r.steps << " steps (" << r.rejected_steps
                  << " rejected), final strain " << r.strain.back() << " at t = " << r.time.back()
                  << " s; results in " << out.directory() << "/\n";
        return 0;
      }
    };
  }  // namespace

  std::unique_ptr<Command> make_chain_command() { return std::make_unique<ChainCommand>(); }
}  // namespace pscreep
