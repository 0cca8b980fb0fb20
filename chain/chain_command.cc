#include "chain_command.h"

#include "chain_creep.h"

#include "../common/creep_conditions.h"
#include "../common/input_error.h"
#include "../common/parameters.h"
#include "../common/physical_ranges.h"
#include "../common/progress.h"
#include "../common/run_directory.h"

#include <iostream>

namespace pscreep::chain
{
  namespace
  {
    using dealii::ParameterHandler;
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;

    nlohmann::json family_json(const FamilySeries &f)
    {
      return {{"a", f.a.back()},
              {"a0", f.a0.back()},
              {"N", f.N.back()},
              {"delta_u", f.delta_u.back()},
              {"rate", f.rate.back()}};
    }

    void write_family(HDF5File &h5, const std::string &group, const FamilySeries &f)
    {
      h5.write(group + "/a", f.a, "m");
      h5.write(group + "/a0", f.a0, "m");
      h5.write(group + "/N", f.N, "N");
      h5.write(group + "/delta_u", f.delta_u, "m");
      h5.write(group + "/rate", f.rate, "m/s");
    }

    /// Everything `pscreep chain` reads, bound to its entries and validated before the output
    /// directory is touched.
    struct ChainInput
    {
      ChainSetup setup;
      double temperature = 873.;  // K
      double retardation = 1.;    // f_r
      ChainRunParameters run;
      RateLawParameters rate_law;
      ContactLawParameters contact_law;
      FlatGeometryParameters flat_geometry;
      Material material;

      void add_parameters(ParameterHandler &prm)
      {
        prm.enter_subsection("Chain");
        add_parameter(prm, "Number of grains", setup.n_grains, "-", "Identical spheres in the chain.", Integer(1));
        add_parameter(prm, "Grain radius", setup.radius, "m", "Radius r of every sphere.", Double(0.));
        add_parameter(prm, "Initial grain-grain flat radius", setup.initial_flat_grain_grain, "m",
                      "a0 of the grain-grain contacts at t = 0 (sets h0 by the cap geometry).", Double(0.));
        add_parameter(prm, "Initial grain-wall flat radius", setup.initial_flat_grain_wall, "m",
                      "a0 of the two grain-wall contacts at t = 0.", Double(0.));
        add_parameter(prm, "Loading mode", setup.loading,
                      {{"oedometric", ChainLoading::oedometric}, {"isostatic", ChainLoading::isostatic}}, "-",
                      "oedometric: constant wall force N = 4 r^2 p; isostatic (fixed packing): "
                      "N = 4 r^2 (1 - eps)^2 p.");
        prm.leave_subsection();

        prm.enter_subsection("Conditions");
        add_parameter(prm, "Temperature", temperature, "K", "Temperature T.", Double(0.));
        add_parameter(prm, "Pressure", setup.pressure, "Pa",
                      "Effective pressure p (p_x in oedometric mode, p_c in isostatic mode).", Double(0.));
        add_parameter(prm, "Film retardation f_r", retardation, "-",
                      "Retardation factor of diffusion in the film, D = f_r D_m (1: fast, 1e-3: slow).", Double(0.));
        prm.leave_subsection();

        prm.enter_subsection("Time stepping");
        add_parameter(prm, "Relative tolerance", run.integrator.relative_tolerance, "-",
                      "Local error tolerance of the embedded Bogacki-Shampine 3(2) pair on every Delta u.", Double(0.));
        add_parameter(prm, "Absolute tolerance", run.integrator.absolute_tolerance, "m",
                      "Error floor on Delta u where Delta u is still ~0 (first steps).", Double(0.));
        add_parameter(prm, "Stop strain", run.stop_strain, "-", "The run stops when the strain reaches this value.",
                      Double(0., 1.));
        add_parameter(prm, "Report strains", run.report_strains, "-",
                      "Strains at which summary.json reports the time (time_at_strain).",
                      dealii::Patterns::List(Double(0., 1.)));
        add_parameter(prm, "Final time", run.final_time, "s",
                      "The run stops at this time if the stop strain is not reached.", Double(0.));
        add_parameter(prm, "Maximum number of steps", run.max_steps, "-", "Upper bound on accepted time steps.",
                      Integer(1));
        prm.leave_subsection();

        rate_law.add_parameters(prm);
        contact_law.add_parameters(prm);
        flat_geometry.add_parameters(prm);
        material.add_parameters(prm);
      }

      void validate() const
      {
        require_temperature("Conditions/Temperature", temperature);
        require_pressure("Conditions/Pressure", setup.pressure);
        require_retardation("Conditions/Film retardation f_r", retardation);
        // State, stages and equilibrium of the integrator: about 40 doubles per grain.
        require_memory("Chain/Number of grains", setup.n_grains, 320. * setup.n_grains);
        run.report_strains.check("Time stepping/Report strains");
        require_positive("Time stepping/Relative tolerance", run.integrator.relative_tolerance, "");
        require_positive("Time stepping/Absolute tolerance", run.integrator.absolute_tolerance, "m");
        require_positive("Time stepping/Final time", run.final_time, "s");
        if (!(run.stop_strain > 0. && run.stop_strain < 1.))
          throw_out_of_range("Time stepping/Stop strain", run.stop_strain, "in (0, 1)");
      }
    };

    void write_results(const RunDirectory &out, const ChainSetup &setup, const ChainResult &r, const RateLaw &law,
                       const NormalContactLaw &contact_law)
    {
      out.write_results([&](HDF5File &h5) {
        h5.write("/time_series/time", r.time, "s");
        h5.write("/time_series/strain", r.strain, "1");
        h5.write("/time_series/time_step", r.time_step, "s");
        if (setup.n_grains > 1) write_family(h5, "/time_series/grain_grain", r.grain_grain);
        write_family(h5, "/time_series/grain_wall", r.grain_wall);
        h5.write_attribute("/", "rate_law", law.description());
        h5.write_attribute("/", "contact_law", contact_law.description());
      });
    }

    /// Recorded states whose contacts left the calibrated ranges of a and mean stress.
    nlohmann::json validity_json(const RateLaw &law, const ChainResult &r,
                                 const std::vector<std::string> &conditions_outside)
    {
      std::size_t outside = 0;
      for (const FamilySeries *f : {&r.grain_grain, &r.grain_wall})
        for (std::size_t i = 0; i < f->a.size(); ++i) outside += law.validity.contact_outside(f->N[i], f->a[i]);
      if (outside > 0)
        std::cerr << "pscreep chain: warning: " << outside
                  << " recorded contact states lie outside the calibrated ranges of a or mean stress\n";
      return {{"ranges_known", law.validity.known},
              {"conditions_outside", conditions_outside},
              {"recorded_contact_states_outside", outside}};
    }

    nlohmann::json summary_json(const ChainInput &in, const GrainChain &chain, const ChainResult &r, const RateLaw &law,
                                const NormalContactLaw &contact_law, const std::vector<std::string> &conditions_outside)
    {
      nlohmann::json summary;
      nlohmann::json tas = nlohmann::json::object();
      for (double e : in.run.report_strains)
        {
          const auto it = r.time_at_strain.find(e);
          tas[format_number(e)] = it == r.time_at_strain.end() ? nlohmann::json(nullptr) : nlohmann::json(it->second);
        }
      summary["time_at_strain"] = tas;
      summary["final_strain"] = r.strain.back();
      summary["final_time"] = r.time.back();
      summary["stop_reason"] = r.stop_reason;
      if (in.setup.n_grains > 1) summary["final_grain_grain"] = family_json(r.grain_grain);
      summary["final_grain_wall"] = family_json(r.grain_wall);
      summary["initial_wall_distance"] = chain.initial_wall_distance();
      summary["rate_law"] = law.description();
      summary["contact_law"] = contact_law.description();
      summary["rate_law_validity"] = validity_json(law, r, conditions_outside);
      summary["conditions"] =
        conditions_json({in.setup.loading == ChainLoading::isostatic ? "1d_isostatic" : "1d_oedometric", in.temperature,
                         in.setup.pressure, in.retardation, in.setup.radius});
      summary["steps"] = r.steps;
      summary["rejected_steps"] = r.rejected_steps;
      summary["units"] = {{"time", "s"},    {"a", "m"},      {"a0", "m"},    {"N", "N"},
                          {"delta_u", "m"}, {"rate", "m/s"}, {"strain", "1"}};
      return summary;
    }

    class ChainCommand : public Command
    {
    public:
      std::string name() const override { return "chain"; }
      std::string summary() const override
      {
        return "pressure-solution creep of a 1-D chain of grains between two walls";
      }

      void declare_parameters(ParameterHandler &prm) override { in_.add_parameters(prm); }

      int run(ParameterHandler &prm, const CommandOptions &options) override
      {
        // 1. Validate everything before the output directory is touched.
        in_.validate();
        const auto law = create_rate_law(in_.rate_law);
        const auto contact_law = create_contact_law(in_.contact_law);
        const auto geometry = run_flat_geometry(in_.flat_geometry, law->flat_geometry, law->source);
        in_.material.validate();
        const ChainSetup &setup = in_.setup;
        const GrainChain chain(setup, in_.material, *contact_law, *geometry);
        const ContactKinetics kinetics = in_.material.kinetics(in_.temperature, in_.retardation);
        const auto conditions_outside = check_rate_law_validity(*law, in_.temperature, in_.retardation, setup.radius);

        // 2. Run.
        if (options.check_only) return 0;
        RunDirectory out(options.output_directory, name(), run_claim(prm, options));
        out.write_parameters(prm);
        std::cerr << "pscreep chain: " << setup.n_grains << " grains, "
                  << (setup.loading == ChainLoading::isostatic ? "isostatic" : "oedometric")
                  << ", T = " << in_.temperature << " K, p = " << setup.pressure << " Pa, f_r = " << in_.retardation
                  << "; " << law->description() << "; flat geometry " << geometry->description() << "\n";
        ProgressReporter progress("chain");
        const ChainResult r = run_chain_creep(chain, kinetics, *law, in_.run, &progress);
        if (r.stop_reason != "stop strain")
          std::cerr << "pscreep chain: warning: stopped by " << r.stop_reason << " at strain " << r.strain.back()
                    << " before the stop strain " << in_.run.stop_strain << "\n";

        // 3. Outputs.
        write_results(out, setup, r, *law, *contact_law);
        nlohmann::json summary = summary_json(in_, chain, r, *law, *contact_law, conditions_outside);
        summary["flat_geometry"] = geometry->description();
        out.write_summary(summary);
        std::cerr << "pscreep chain: " << r.steps << " steps (" << r.rejected_steps << " rejected), final strain "
                  << r.strain.back() << " at t = " << r.time.back() << " s; results in " << out.directory() << "/\n";
        return 0;
      }

    private:
      ChainInput in_;
    };
  }  // namespace

  std::unique_ptr<Command> make_chain_command() { return std::make_unique<ChainCommand>(); }
}  // namespace pscreep::chain
