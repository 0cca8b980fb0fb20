#include "contact_command.h"

#include "contact_evolution.h"
#include "elastic_contact.h"

#include "../common/hdf5_checksum.h"
#include "../common/input_error.h"
#include "../common/parameters.h"
#include "../common/progress.h"
#include "../common/resume.h"
#include "../common/run_directory.h"
#include "../laws/eq7_rate_law.h"

#include <deal.II/base/parameter_handler.h>

#include <filesystem>
#include <iomanip>
#include <iostream>

namespace pscreep::contact_fem
{
  namespace
  {
    using dealii::ParameterHandler;
    using dealii::Patterns::Selection;

    /// What a --resume may change: the stops and the step limit.
    const std::vector<std::string> continuations = {"Time stepping/Stop Delta u", "Time stepping/Stop contact radius",
                                                    "Time stepping/Final time",
                                                    "Time stepping/Maximum number of steps"};

    /// Section "Elastic": the load table of Mode = elastic.
    struct ElasticParameters
    {
      std::string control = "force";
      NumberList loads{"0.01, 0.05, 0.1, 0.5, 1"};

      bool force_control() const { return control == "force"; }

      void add_parameters(ParameterHandler &prm)
      {
        prm.enter_subsection("Elastic");
        add_parameter(prm, "Control", control, "-",
                      "force: each load is a normal force N (N); approach: each load is Delta h (m) "
                      "of the contact family.",
                      Selection("force|approach"));
        add_parameter(prm, "Loads", loads, "N or m",
                      "Comma-separated list of loads; one solve (and one mesh) per load.",
                      dealii::Patterns::List(dealii::Patterns::Double()));
        prm.leave_subsection();
      }

      /// Each load must give a contact radius within small-strain contact theory.
      void validate(const ContactGeometry &geometry, const Material &material) const
      {
        loads.check("Elastic/Loads");
        if (loads.empty()) throw InputError("Elastic/Loads: give at least one load");
        for (const double l : loads) require_positive("Elastic/Loads", l, force_control() ? "N" : "m");
        for (const double load : loads)
          {
            const double a = (force_control() ? digby_from_force(geometry, material, load)
                                              : digby_from_approach(geometry, material, load))
                               .radius;
            if (!(a <= 0.5 * geometry.grain_radius))
              throw_out_of_range("Elastic/Loads", load,
                                 "smaller: it gives a contact radius " + std::to_string(a) +
                                   " m > 0.5 R, outside small-strain contact theory");
          }
      }
    };

    /// Everything `pscreep contact` reads, bound to its entries.
    struct ContactInput
    {
      std::string mode = "elastic";
      EvolutionParameters evolution;  // its geometry, mesh, contact solver and material serve both modes
      ElasticParameters elastic;
      bool write_vtu = true;

      void add_parameters(ParameterHandler &prm)
      {
        add_parameter(prm, "Mode", mode, "-",
                      "elastic: load table (section Elastic); evolution: pressure-solution creep of the contact.",
                      Selection("elastic|evolution"));
        evolution.geometry.add_parameters(prm);
        evolution.mesh.add_parameters(prm);
        add_contact_solver_parameters(prm, evolution.contact_solver);
        elastic.add_parameters(prm);
        prm.enter_subsection("Output");
        add_parameter(prm, "Write VTU", write_vtu, "-",
                      "Write displacement and stress fields of the grain (VTU, for ParaView).");
        prm.leave_subsection();
        evolution.add_parameters(prm);
        evolution.material.add_parameters(prm);
      }
    };

    std::vector<ElasticLoadResult> solve_loads(const ElasticParameters &settings, ElasticContact &contact,
                                               const RunDirectory &out, bool write_vtu)
    {
      std::vector<ElasticLoadResult> results;
      for (std::size_t k = 0; k < settings.loads.size(); ++k)
        {
          const double load = settings.loads[k];
          results.push_back(settings.force_control() ? contact.solve_force(load) : contact.solve_approach(load));
          const ElasticLoadResult &r = results.back();
          std::cerr << std::setprecision(5) << "  N = " << r.force << " N: a = " << r.contact_radius << " m (Digby "
                    << r.digby.radius << "), Delta h = " << r.approach << " m (Digby " << r.digby.approach
                    << "), max stress " << r.max_stress << " Pa; " << r.active_set_iterations
                    << " active-set iterations, " << r.n_cells << " cells, " << r.setup_seconds + r.solve_seconds
                    << " s\n";
          if (write_vtu) contact.output_results(out.file("elastic_load_" + std::to_string(k) + ".vtu"));
        }
      return results;
    }

    void write_elastic_results(const RunDirectory &out, const std::vector<ElasticLoadResult> &results,
                               const ContactGeometry &geometry)
    {
      auto column = [&](auto member) {
        std::vector<double> v;
        for (const auto &r : results) v.push_back(member(r));
        return v;
      };
      out.write_results([&](HDF5File &h5) {
        h5.write("/elastic/force", column([](const auto &r) { return r.force; }), "N");
        h5.write("/elastic/approach", column([](const auto &r) { return r.approach; }), "m");
        h5.write("/elastic/grain_approach", column([](const auto &r) { return r.grain_approach; }), "m");
        h5.write("/elastic/contact_radius", column([](const auto &r) { return r.contact_radius; }), "m");
        h5.write("/elastic/max_stress", column([](const auto &r) { return r.max_stress; }), "Pa");
        h5.write("/elastic/mean_stress", column([](const auto &r) { return r.mean_stress; }), "Pa");
        h5.write("/elastic/pressure_integral", column([](const auto &r) { return r.pressure_integral; }), "N");
        h5.write("/elastic/digby_contact_radius", column([](const auto &r) { return r.digby.radius; }), "m");
        h5.write("/elastic/digby_approach", column([](const auto &r) { return r.digby.approach; }), "m");
        h5.write("/elastic/digby_force_at_approach", column([](const auto &r) { return r.digby_force_at_approach; }),
                 "N");
        h5.write("/elastic/active_set_iterations",
                 column([](const auto &r) { return double(r.active_set_iterations); }), "1");
        for (std::size_t k = 0; k < results.size(); ++k)
          {
            const std::string g = "/elastic/profiles/load_" + std::to_string(k);
            h5.write(g + "/r", results[k].r, "m");
            h5.write(g + "/sigma_n", results[k].sigma_n, "Pa");
            h5.write(g + "/gap", results[k].gap, "m");
            h5.write(g + "/surface_profile", results[k].profile, "m");
          }
        h5.write_attribute("/", "contact_family", geometry.family_name());
      });
    }

    nlohmann::json elastic_summary(const std::vector<ElasticLoadResult> &results, const ContactGeometry &geometry)
    {
      nlohmann::json table = nlohmann::json::array();
      for (const auto &r : results)
        table.push_back({{"N", r.force},
                         {"a", r.contact_radius},
                         {"approach", r.approach},
                         {"grain_approach", r.grain_approach},
                         {"max_stress", r.max_stress},
                         {"mean_stress", r.mean_stress},
                         {"pressure_integral", r.pressure_integral},
                         {"digby_a", r.digby.radius},
                         {"digby_approach", r.digby.approach},
                         {"active_set_iterations", r.active_set_iterations},
                         {"cells", r.n_cells},
                         {"dofs", r.n_dofs},
                         {"wall_seconds", r.setup_seconds + r.solve_seconds}});
      nlohmann::json summary;
      summary["mode"] = "elastic";
      summary["contact_family"] = geometry.family_name();
      summary["grain_radius"] = geometry.grain_radius;
      summary["initial_flat_radius"] = geometry.initial_flat_radius;
      summary["loads"] = table;
      summary["units"] = {{"N", "N"},
                          {"a", "m"},
                          {"approach", "m"},
                          {"max_stress", "Pa"},
                          {"mean_stress", "Pa"},
                          {"pressure_integral", "N"},
                          {"wall_seconds", "s"}};
      return summary;
    }

    int run_elastic(ParameterHandler &prm, const CommandOptions &options, const ContactInput &in)
    {
      const ContactGeometry &geometry = in.evolution.geometry;
      const Material &material = in.evolution.material;
      in.elastic.validate(geometry, material);
      in.evolution.mesh.require_memory_fits();

      RunDirectory out(options.output_directory, "contact", run_claim(prm, options));
      out.write_parameters(prm);
      std::cerr << "pscreep contact (elastic): " << geometry.family_name() << ", R = " << geometry.grain_radius
                << " m, a0 = " << geometry.initial_flat_radius << " m, " << in.elastic.loads.size() << " load(s)\n";
      ElasticContact contact(geometry, material, in.evolution.mesh, in.evolution.contact_solver);
      const std::vector<ElasticLoadResult> results = solve_loads(in.elastic, contact, out, in.write_vtu);
      write_elastic_results(out, results, geometry);
      out.write_summary(elastic_summary(results, geometry));
      std::cerr << "pscreep contact: results in " << out.directory() << "/\n";
      return 0;
    }

    int run_evolution(ParameterHandler &prm, const CommandOptions &options, const EvolutionParameters &p,
                      bool write_vtu)
    {
      p.validate();
      const std::string from = (std::filesystem::path(options.resume_directory) / "checkpoint.h5").string();
      const std::string key = parameters_key(prm, continuations);
      if (!options.resume_directory.empty())
        {
          if (!std::filesystem::exists(from))
            throw InputError("--resume: no checkpoint.h5 in '" + options.resume_directory + "'");
          require_checkpoint_of(from, key);
        }
      RunDirectory out(options.output_directory, "contact", run_claim(prm, options));
      out.write_parameters(prm, options.resume_notes);
      const std::string checkpoint = out.file("checkpoint.h5");
      std::cerr << "pscreep contact (evolution): " << p.geometry.family_name() << ", R = " << p.geometry.grain_radius
                << " m, a0 = " << p.geometry.initial_flat_radius << " m, N = " << p.normal_force
                << " N, T = " << p.temperature << " K, f_r = " << p.retardation_fr
                << (options.resume_directory.empty() ? "" : ", resumed from " + checkpoint) << "\n";
      ContactEvolution evolution(p);
      evolution.set_checkpoint_file(checkpoint, key);
      if (!options.resume_directory.empty()) evolution.resume_from(from);
      if (write_vtu)
        evolution.set_snapshot_callback([&](unsigned int k, const std::function<void(const std::string &)> &write) {
          write(out.file("evolution_profile_" + std::to_string(k) + ".vtu"));
        });
      ProgressReporter progress("contact");
      evolution.set_progress(&progress);
      EvolutionResult r = evolution.run();
      const EvolutionSeries &s = r.series;
      progress.finish(s.time.back(), s.delta_u.back() / p.geometry.grain_radius);

      out.write_results([&](HDF5File &h5) {
        write_evolution_datasets(h5, r);
        h5.write_attribute("/", "contact_family", p.geometry.family_name());
        h5.write_attribute("/", "rate_law", laws::Eq7RateLaw().description());
      });
      nlohmann::json summary;
      summary["mode"] = "evolution";
      summary["contact_family"] = p.geometry.family_name();
      summary["stop_reason"] = r.stop_reason;
      summary["steps"] = r.steps;
      summary["rejected_steps"] = r.rejected_steps;
      summary["remeshes"] = r.remeshes;
      if (p.mesh.follow_dissolved_surface) summary["surface_updates"] = r.surface_updates;
      summary["wall_seconds"] = r.wall_seconds;
      summary["final_time"] = s.time.back();
      summary["final_delta_u"] = s.delta_u.back();
      summary["final_contact_radius"] = s.contact_radius.back();
      summary["final_flat_radius"] = s.flat_radius.back();
      summary["final_rate_ratio"] = s.rate_ratio.back();
      summary["initial_contact_radius"] = s.contact_radius.front();
      summary["initial_rate_ratio"] = s.rate_ratio.front();
      summary["profiles"] = r.profiles.size();
      summary["units"] = {{"final_time", "s"},
                          {"final_delta_u", "m"},
                          {"final_contact_radius", "m"},
                          {"final_flat_radius", "m"},
                          {"wall_seconds", "s"}};
      out.write_summary(summary);
      std::cerr << "pscreep contact: " << r.steps << " steps (" << r.rejected_steps << " rejected, " << r.remeshes
                << " re-meshes), Delta u = " << s.delta_u.back() << " m at t = " << s.time.back()
                << " s, a = " << s.contact_radius.back() << " m, FEM/eq. 7 rate " << s.rate_ratio.back() << " ("
                << r.stop_reason << "); results in " << out.directory() << "/\n";
      return 0;
    }

    class ContactCommand : public Command
    {
    public:
      std::string name() const override { return "contact"; }
      std::string summary() const override
      {
        return "finite-element grain contact: elastic (Hertz/Digby) or pressure-solution evolution";
      }
      bool supports_resume() const override { return true; }
      std::vector<std::string> resume_continuations() const override { return continuations; }

      void declare_parameters(ParameterHandler &prm) override { in_.add_parameters(prm); }

      int run(ParameterHandler &prm, const CommandOptions &options) override
      {
        // Validate everything before the output directory is touched.
        in_.evolution.geometry.validate();
        in_.evolution.material.validate();
        if (in_.mode == "elastic")
          {
            if (!options.resume_directory.empty()) throw InputError("--resume applies to Mode = evolution only");
            return run_elastic(prm, options, in_);
          }
        return run_evolution(prm, options, in_.evolution, in_.write_vtu);
      }

    private:
      ContactInput in_;
    };
  }  // namespace

  std::unique_ptr<Command> make_contact_command() { return std::make_unique<ContactCommand>(); }
}  // namespace pscreep::contact_fem
