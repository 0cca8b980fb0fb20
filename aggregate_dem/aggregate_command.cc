#include "aggregate_command.h"

#include "aggregate_creep.h"
#include "compaction.h"
#include "pack_io.h"
#include "parallel.h"
#include "preparation.h"

#include "../common/input_error.h"
#include "../common/material.h"
#include "../common/rate_law.h"
#include "../common/parameters.h"
#include "../common/progress.h"
#include "../common/run_directory.h"

#include <chrono>
#include <filesystem>
#include <iostream>

namespace pscreep
{
  namespace
  {
    /// Contacts whose stressed radius or mean stress leave the law's calibrated ranges.
    std::size_t contacts_outside(const RateLaw &law, const std::vector<ContactForce> &contacts)
    {
      std::size_t n = 0;
      for (const ContactForce &c : contacts) n += law.validity.contact_outside(c.state.force, c.state.radius);
      return n;
    }

    using dealii::ParameterHandler;

    /// Everything the command reads, validated before the output directory is touched.
    struct AggregateInput
    {
      std::string task;
      PackSettings pack;
      std::string pack_file;
      double grain_size_scaling = 1.;
      EquilibriumSettings equilibrium;
      PreparationSettings preparation;
      CompactionSettings compaction;
      CreepSettings creep;
      Material material;
      bool write_vtp = true;

      void parse(ParameterHandler &prm)
      {
        prm.enter_subsection("Aggregate");
        task = prm.get("Task");
        prm.leave_subsection();
        pack.parse_parameters(prm);
        prm.enter_subsection("Pack");
        pack_file = prm.get("Prepared pack file");
        grain_size_scaling = prm.get_double("Grain size scaling");
        prm.leave_subsection();
        require_positive("Pack/Grain size scaling", grain_size_scaling, "");
        equilibrium.parse_parameters(prm);
        preparation.parse_parameters(prm);
        compaction.parse_parameters(prm);
        creep.parse_parameters(prm);
        material.parse_parameters(prm);
        prm.enter_subsection("Output");
        write_vtp = prm.get_bool("Write VTP");
        prm.leave_subsection();
      }

      ContactLaw law() const
      {
        return {material.contact_modulus_grain_grain(), material.contact_modulus_grain_wall(),
                preparation.new_contact_flat_radius};
      }
    };

    /// Grain-size scaling s: the new-contact a0 is a length of the pack too (exact invariance
    /// of the p_c-strain curve under eqs. 5-6).
    ContactLaw scaled(ContactLaw law, double s)
    {
      law.new_contact_flat_radius *= s;
      return law;
    }

    double seconds_since(std::chrono::steady_clock::time_point t0)
    {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }

    void write_snapshot(const RunDirectory &out, HDF5File &h5, const std::string &name,
                        const SpherePack &pack, const ContactMemoryMap &memory, const ContactLaw &law,
                        bool vtp)
    {
      const auto contacts = find_contacts(pack, memory, law);
      write_pack(h5, "/snapshots/" + name, pack, memory);
      write_contacts(h5, "/snapshots/" + name, contacts);
      if (vtp)
        {
          write_vtp_spheres(out.file("spheres_" + name + ".vtp"), pack, contacts);
          write_vtp_contacts(out.file("contacts_" + name + ".vtp"), pack, contacts);
        }
    }

    void write_compaction_table(HDF5File &h5, const std::vector<CompactionRecord> &records)
    {
      std::vector<double> p, phi, L, nc, z, znr, nr, agg, agg_s, agw, agw_s, N, N_s, px, py, pz;
      for (const auto &r : records)
        {
          const PackStatistics &s = r.statistics;
          p.push_back(r.target_pressure);
          phi.push_back(s.porosity);
          L.push_back(s.box_side);
          nc.push_back(s.n_contacts);
          z.push_back(s.coordination);
          znr.push_back(s.coordination_without_rattlers);
          nr.push_back(s.n_rattlers);
          agg.push_back(s.a_grain_grain.mean);
          agg_s.push_back(s.a_grain_grain.std);
          agw.push_back(s.a_grain_wall.mean);
          agw_s.push_back(s.a_grain_wall.std);
          N.push_back(s.N_all.mean);
          N_s.push_back(s.N_all.std);
          px.push_back(s.p_x);
          py.push_back(s.p_y);
          pz.push_back(s.p_z);
        }
      const std::string g = "/dry_compaction/";
      h5.write(g + "confining_pressure", p, "Pa");
      h5.write(g + "porosity", phi, "1");
      h5.write(g + "box_side", L, "m");
      h5.write(g + "contacts", nc, "1");
      h5.write(g + "coordination", z, "1");
      h5.write(g + "coordination_without_rattlers", znr, "1");
      h5.write(g + "rattlers", nr, "1");
      h5.write(g + "a_grain_grain_mean", agg, "m");
      h5.write(g + "a_grain_grain_std", agg_s, "m");
      h5.write(g + "a_grain_wall_mean", agw, "m");
      h5.write(g + "a_grain_wall_std", agw_s, "m");
      h5.write(g + "N_mean", N, "N");
      h5.write(g + "N_std", N_s, "N");
      h5.write(g + "p_x", px, "Pa");
      h5.write(g + "p_y", py, "Pa");
      h5.write(g + "p_z", pz, "Pa");
    }

    class AggregateCommand : public Command
    {
    public:
      std::string name() const override { return "aggregate"; }
      std::string summary() const override
      {
        return "sphere packs: preparation, dry isostatic compaction, pressure-solution creep";
      }
      bool supports_resume() const override { return true; }

      void declare_parameters(ParameterHandler &prm) const override
      {
        prm.enter_subsection("Aggregate");
        declare_entry(prm, "Task", "prepare", dealii::Patterns::Selection("prepare|creep"), "-",
                      "prepare: generate and prepare a pack (or load 'Pack/Prepared pack file'), save it, "
                      "then dry compaction; creep: pressure-solution creep of a prepared pack.");
        prm.leave_subsection();
        PackSettings::declare_parameters(prm);
        prm.enter_subsection("Pack");
        declare_entry(prm, "Prepared pack file", "", dealii::Patterns::Anything(), "path",
                      "A prepared_pack.h5 of an earlier run; empty: generate and prepare a new pack.");
        declare_entry(prm, "Grain size scaling", 1., dealii::Patterns::Double(), "-",
                      "s: every length of the prepared pack (radii, positions, box, flats) is multiplied by s.");
        prm.leave_subsection();
        EquilibriumSettings::declare_parameters(prm);
        PreparationSettings::declare_parameters(prm);
        CompactionSettings::declare_parameters(prm);
        CreepSettings::declare_parameters(prm);
        prm.enter_subsection("Output");
        declare_entry(prm, "Write VTP", "true", dealii::Patterns::Bool(), "-",
                      "ParaView files of the spheres and the contact network at the main states.");
        prm.leave_subsection();
        declare_rate_law_parameters(prm);
        Material::declare_parameters(prm);
      }

      int run(ParameterHandler &prm, const CommandOptions &options) const override
      {
        // 1. Read and validate everything before the output directory is touched.
        AggregateInput in;
        in.parse(prm);
        const ContactLaw law = in.law();
        const auto rate_law = create_rate_law(prm);
        const std::string checkpoint =
          options.resume_directory.empty() ? "" : (std::filesystem::path(options.resume_directory) / "checkpoint.h5").string();
        if (!checkpoint.empty() && (in.task != "creep" || !std::filesystem::exists(checkpoint)))
          throw InputError("--resume " + options.resume_directory + ": no creep checkpoint there (" + checkpoint + ")");
        SpherePack pack;
        ContactMemoryMap memory;
        if (checkpoint.empty())
          {
            if (!in.pack_file.empty()) read_prepared_pack(in.pack_file, pack, memory);
            else pack = generate_random_pack(in.pack);
          }

        // A calibrated law outside its ranges: refused here, or warned about (as the chain does).
        // The grain radius compared is the pack's mean radius (the FEM's R).
        const double mean_radius = (pack.size() > 0 ? pack.mean_radius() : in.pack.mean_radius) * in.grain_size_scaling;
        const auto conditions_outside =
          in.task == "creep" ? check_rate_law_validity(*rate_law, in.creep.temperature, in.creep.retardation, mean_radius)
                             : std::vector<std::string>();

        if (options.check_only) return 0;
        RunDirectory out(options.output_directory, name());
        if (checkpoint.empty()) out.write_parameters(prm);
        if (in.task == "prepare") return prepare(in, law, pack, memory, out);
        return creep(in, law, *rate_law, pack, memory, checkpoint, conditions_outside, out);
      }

    private:
      int creep(const AggregateInput &in, const ContactLaw &law_unscaled, const RateLaw &rate_law, SpherePack &pack,
                ContactMemoryMap &memory, const std::string &checkpoint,
                const std::vector<std::string> &conditions_outside, const RunDirectory &out) const
      {
        const auto t0 = std::chrono::steady_clock::now();
        nlohmann::json summary;
        if (checkpoint.empty() && in.pack_file.empty())
          {
            std::cerr << "pscreep aggregate: preparing " << pack.size() << " spheres (seed " << in.pack.seed << ")\n";
            PackPreparation prep(in.preparation, law_unscaled, in.equilibrium);
            summary["preparation"] = prep.run(pack, memory, true).to_json();
            out.write_results([&](HDF5File &h5) {
              h5.write_attribute("/", "format", prepared_pack_format());
              write_pack(h5, "/pack", pack, memory);
            }, "prepared_pack.h5");
          }
        if (checkpoint.empty() && in.grain_size_scaling != 1.)
          {
            pack.scale(in.grain_size_scaling);
            memory.scale(in.grain_size_scaling);
          }
        const ContactLaw law = scaled(law_unscaled, in.grain_size_scaling);
        const ContactKinetics kinetics = in.material.kinetics(in.creep.temperature, in.creep.retardation);
        AggregateCreep creep(pack, memory, law, in.equilibrium, rate_law, kinetics, in.creep);
        if (checkpoint.empty())
          creep.setup();
        else
          {
            creep.restore(checkpoint);
            std::cerr << "pscreep aggregate: resuming from " << checkpoint << " at t = " << creep.series().last("time")
                      << " s\n";
          }
        std::cerr << "pscreep aggregate: creep of " << creep.pack().size() << " spheres at p_c = "
                  << in.creep.confining_pressure << " Pa, T = " << in.creep.temperature << " K, f_r = "
                  << in.creep.retardation << "; " << rate_law.description() << "\n";
        const std::size_t outside_initial = contacts_outside(rate_law, creep.contacts());
        const auto t1 = std::chrono::steady_clock::now();
        ProgressReporter progress("aggregate creep");
        creep.run(out.file("checkpoint.h5"), &progress, [&](const std::string &name) {
          out.write_results([&](HDF5File &h5) {
            write_pack(h5, "/pack", creep.pack(), creep.memory());
            write_contacts(h5, "/pack", creep.contacts());
            h5.write("/time", {creep.series().last("time")}, "s");
          }, "snapshot_" + name + ".h5");
          if (in.creep.vtp_snapshots || (in.write_vtp && (name == "initial" || name == "final")))
            {
              const auto contacts = creep.contacts();
              write_vtp_spheres(out.file("spheres_" + name + ".vtp"), creep.pack(), contacts);
              write_vtp_contacts(out.file("contacts_" + name + ".vtp"), creep.pack(), contacts);
            }
        });
        const double creep_seconds = seconds_since(t1);
        out.write_results([&](HDF5File &h5) {
          creep.write_time_series(h5, "/time_series");
          write_pack(h5, "/final", creep.pack(), creep.memory());
          write_contacts(h5, "/final", creep.contacts());
          h5.write_attribute("/", "rate_law", rate_law.description());
        });
        summary.update(creep.summary());
        summary["n_spheres"] = creep.pack().size();
        summary["threads"] = thread_count();
        summary["grain_size_scaling"] = in.grain_size_scaling;
        summary["seconds"] = {{"total", seconds_since(t0)}, {"creep", creep_seconds}};
        {
          // Contacts whose a or mean stress lie outside the calibrated ranges, at the start of
          // the creep (or of the resumed part) and at its end.
          const std::size_t outside_final = contacts_outside(rate_law, creep.contacts());
          summary["rate_law_validity"] = {{"ranges_known", rate_law.validity.known},
                                          {"conditions_outside", conditions_outside},
                                          {"contacts_outside_at_start", outside_initial},
                                          {"contacts_outside_at_end", outside_final}};
          if (outside_initial + outside_final > 0)
            std::cerr << "pscreep aggregate: warning: " << outside_initial << " contacts at the start and "
                      << outside_final << " at the end lie outside the calibrated ranges of a or mean stress\n";
        }
        summary["units"] = {{"time", "s"}, {"pressure", "Pa"}, {"box_side", "m"}, {"a", "m"}, {"N", "N"},
                            {"porosity", "1"}, {"strain", "1"}, {"seconds", "s (wall time)"}};
        out.write_summary(summary);
        std::cerr << "pscreep aggregate: " << creep.summary()["steps"] << " steps, stopped by "
                  << creep.stop_reason() << " at t = " << creep.series().last("time") << " s, porosity "
                  << creep.series().last("porosity") << "; results in " << out.directory() << "/\n";
        return 0;
      }

      int prepare(const AggregateInput &in, const ContactLaw &law_unscaled, SpherePack &pack, ContactMemoryMap &memory,
                  const RunDirectory &out) const
      {
        nlohmann::json summary;
        const auto t0 = std::chrono::steady_clock::now();
        if (in.pack_file.empty())
          {
            std::cerr << "pscreep aggregate: preparing " << pack.size() << " spheres (seed " << in.pack.seed << ")\n";
            PackPreparation prep(in.preparation, law_unscaled, in.equilibrium);
            const PreparationResult r = prep.run(pack, memory, true);
            summary["preparation"] = r.to_json();
            summary["preparation"]["seconds"] = seconds_since(t0);
            out.write_results([&](HDF5File &h5) {
              h5.write_attribute("/", "format", prepared_pack_format());
              write_pack(h5, "/pack", pack, memory);
            }, "prepared_pack.h5");
            summary["prepared_pack_file"] = out.file("prepared_pack.h5");
          }
        else
          summary["prepared_pack_file"] = in.pack_file;
        if (in.grain_size_scaling != 1.)
          {
            pack.scale(in.grain_size_scaling);
            memory.scale(in.grain_size_scaling);
          }
        const ContactLaw law = scaled(law_unscaled, in.grain_size_scaling);
        const double prepared_seconds = seconds_since(t0);
        SpherePack prepared = pack;

        QuasiStaticEquilibrium eq(law, in.equilibrium);
        const auto t1 = std::chrono::steady_clock::now();
        const auto records = dry_compaction(pack, memory, eq, in.compaction, true);
        const double compaction_seconds = seconds_since(t1);

        out.write_results([&](HDF5File &h5) {
          write_compaction_table(h5, records);
          write_snapshot(out, h5, "prepared", prepared, memory, law, in.write_vtp);
          write_snapshot(out, h5, "compacted", pack, memory, law, in.write_vtp);
        });
        nlohmann::json table = nlohmann::json::array();
        for (const auto &r : records) table.push_back(r.to_json());
        summary["dry_compaction"] = table;
        summary["n_spheres"] = pack.size();
        summary["threads"] = thread_count();
        summary["grain_size_scaling"] = in.grain_size_scaling;
        summary["seconds"] = {{"preparation", prepared_seconds}, {"compaction", compaction_seconds}};
        summary["equilibrium_iterations_compaction"] = eq.total_iterations();
        summary["units"] = {{"pressure", "Pa"}, {"box_side", "m"}, {"a", "m"}, {"N", "N"},
                            {"porosity", "1"}, {"seconds", "s (wall time)"}};
        out.write_summary(summary);
        std::cerr << "pscreep aggregate: prepared in " << prepared_seconds << " s, compacted in "
                  << compaction_seconds << " s; results in " << out.directory() << "/\n";
        return 0;
      }
    };
  }  // namespace

  std::unique_ptr<Command> make_aggregate_command() { return std::make_unique<AggregateCommand>(); }
}  // namespace pscreep
