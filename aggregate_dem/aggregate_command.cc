#include "aggregate_command.h"

#include "aggregate_creep.h"
#include "compaction.h"
#include "mirror_tiling.h"
#include "pack_io.h"
#include "parallel.h"
#include "preparation.h"
#include "distributed/distributed_equilibrium.h"

#include "../common/input_error.h"
#include "../common/material.h"
#include "../common/rate_law.h"
#include "../common/parameters.h"
#include "../common/physical_ranges.h"
#include "../common/progress.h"
#include "../common/resume.h"
#include "../common/run_directory.h"

#include <deal.II/base/mpi.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>

namespace pscreep::aggregate_dem
{
  namespace
  {
    /// Ranks of MPI_COMM_WORLD (1 if MPI was not started).
    unsigned int mpi_ranks()
    {
      return dealii::Utilities::MPI::job_supports_mpi() ? dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) : 1;
    }

    /// What a --resume may change: the creep's stops and its step limit.
    const std::vector<std::string> continuations = {"Creep/Stop porosity", "Creep/Stop strain", "Creep/Final time",
                                                    "Creep/Maximum number of steps"};

    /// Contacts whose stressed radius or mean stress leave the law's calibrated ranges.
    std::size_t contacts_outside(const RateLaw &law, const std::vector<ContactForce> &contacts)
    {
      std::size_t n = 0;
      for (const ContactForce &c : contacts) n += law.validity.contact_outside(c.state.force, c.state.radius);
      return n;
    }

    using dealii::ParameterHandler;

    /// Everything the command reads, bound to its entries and validated before the output
    /// directory is touched.
    struct AggregateInput
    {
      std::string task = "prepare";
      PackParameters pack;
      std::string pack_file;
      double grain_size_scaling = 1.;
      long mirror_copies = 1;
      EquilibriumParameters equilibrium;
      PreparationParameters preparation;
      CompactionParameters compaction;
      CreepParameters creep;
      LoadingParameters loading;
      bool write_vtp = true;
      RateLawParameters rate_law;
      FlatGeometryParameters flat_geometry;
      Material material;
      ContactLawParameters contact_law;
      std::unique_ptr<NormalContactLaw> normal_law;  // built by law() from `contact_law`

      void add_parameters(ParameterHandler &prm)
      {
        prm.enter_subsection("Aggregate");
        add_parameter(prm, "Task", task, "-",
                      "prepare: generate and prepare a pack (or load 'Pack/Prepared pack file'), save it, "
                      "then dry compaction; creep: pressure-solution creep of a prepared pack.",
                      dealii::Patterns::Selection("prepare|creep"));
        prm.leave_subsection();
        pack.add_parameters(prm);
        prm.enter_subsection("Pack");
        add_parameter(prm, "Prepared pack file", pack_file, "path",
                      "A prepared_pack.h5 of an earlier run; empty: generate and prepare a new pack.",
                      dealii::Patterns::Anything());
        add_parameter(prm, "Grain size scaling", grain_size_scaling, "-",
                      "s: every length of the prepared pack (radii, positions, box, flats) is multiplied by s.",
                      dealii::Patterns::Double());
        add_parameter(prm, "Mirror copies per axis", mirror_copies, "-",
                      "k: the prepared pack is reflected across its walls into k x k x k copies (k^3 n "
                      "spheres, box k L, the same state; docs/aggregate_dem.md); 1: the pack itself.",
                      dealii::Patterns::Integer());
        prm.leave_subsection();
        equilibrium.add_parameters(prm);
        preparation.add_parameters(prm);
        compaction.add_parameters(prm);
        creep.add_parameters(prm);
        loading.add_parameters(prm);
        prm.enter_subsection("Output");
        add_parameter(prm, "Write VTP", write_vtp, "-",
                      "ParaView files of the spheres and the contact network at the main states.");
        prm.leave_subsection();
        rate_law.add_parameters(prm);
        flat_geometry.add_parameters(prm);
        material.add_parameters(prm);
        contact_law.add_parameters(prm);
      }

      void validate() const
      {
        pack.validate();
        require_positive("Pack/Grain size scaling", grain_size_scaling, "");
        require_count("Pack/Mirror copies per axis", mirror_copies, 1000);
        if (mirror_copies > 1 && pack_file.empty())
          throw InputError("Pack/Mirror copies per axis = " + std::to_string(mirror_copies) +
                           " needs 'Pack/Prepared pack file' (it tiles a prepared pack)");
        equilibrium.validate();
        preparation.validate();
        compaction.validate();
        creep.validate();
        loading.validate();
        material.validate();
      }

      /// The contacts' law; Digby's (the default) goes inline (aggregate_dem/contacts.h).
      ContactLaw law()
      {
        normal_law = create_contact_law(contact_law);
        return {material.contact_modulus_grain_grain(), material.contact_modulus_grain_wall(),
                preparation.new_contact_flat_radius, contact_law.law.model == "digby" ? nullptr : normal_law.get()};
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

    /// ParaView files of the spheres and of the contact network of one state (and the edges
    /// of a periodic cell).
    void write_vtp(const RunDirectory &out, const std::string &name, const SpherePack &pack,
                   const std::vector<ContactForce> &contacts)
    {
      write_vtp_spheres(out.file("spheres_" + name + ".vtp"), pack, contacts);
      write_vtp_contacts(out.file("contacts_" + name + ".vtp"), pack, contacts);
      if (pack.periodic()) write_vtp_cell(out.file("cell_" + name + ".vtp"), pack);
    }

    void write_snapshot(const RunDirectory &out, HDF5File &h5, const std::string &name, const SpherePack &pack,
                        const ContactMemoryMap &memory, const ContactLaw &law, bool vtp)
    {
      const auto contacts = find_contacts(pack, memory, law);
      write_pack(h5, "/snapshots/" + name, pack, memory);
      write_contacts(h5, "/snapshots/" + name, contacts);
      if (vtp) write_vtp(out, name, pack, contacts);
    }

    /// prepared_pack.h5 of the run directory.
    void save_prepared_pack(const SpherePack &pack, const ContactMemoryMap &memory, const RunDirectory &out)
    {
      out.write_results(
        [&](HDF5File &h5) {
          h5.write_attribute("/", "format", prepared_pack_format());
          write_pack(h5, "/pack", pack, memory);
        },
        "prepared_pack.h5");
    }

    /// The equilibrium solver of `law` on `ranks` ranks: one process for 1, else the pack spread
    /// over MPI_COMM_WORLD.
    std::unique_ptr<CreepEquilibrium> equilibrium_solver(const ContactLaw &law, const EquilibriumParameters &settings,
                                                         unsigned int ranks)
    {
      if (ranks > 1) return std::make_unique<DistributedEquilibrium>(MPI_COMM_WORLD, law, settings);
      return std::make_unique<QuasiStaticEquilibrium>(law, settings);
    }

    /// The solvers of a preparation or compaction on `ranks` ranks.
    EquilibriumSolverFactory solver_factory(const EquilibriumParameters &settings, unsigned int ranks)
    {
      return [settings, ranks](const ContactLaw &law) { return equilibrium_solver(law, settings, ranks); };
    }

    /// Generates the pack's preparation path (docs/aggregate_dem.md) on `ranks` ranks and saves
    /// the prepared pack as prepared_pack.h5 (`out`: null on the ranks that do not write);
    /// returns the preparation's summary.
    nlohmann::json prepare_and_save(const AggregateInput &in, const ContactLaw &law, unsigned int ranks,
                                    SpherePack &pack, ContactMemoryMap &memory, const RunDirectory *out)
    {
      if (out)
        std::cerr << "pscreep aggregate: preparing " << pack.size() << " spheres (seed " << in.pack.seed << ")"
                  << (ranks > 1 ? " on " + std::to_string(ranks) + " MPI ranks" : "") << "\n";
      PackPreparation prep(in.preparation, law, in.equilibrium, solver_factory(in.equilibrium, ranks));
      const nlohmann::json summary = prep.run(pack, memory, out != nullptr).to_json();
      if (out) save_prepared_pack(pack, memory, *out);
      return summary;
    }

    /// The k x k x k mirror tiling of the loaded pack, in place (k = 1: the pack itself).
    void tile_pack(long k, SpherePack &pack, ContactMemoryMap &memory, bool verbose)
    {
      if (k == 1) return;
      const double n_tiled = double(k) * k * k * pack.size();
      require_memory("Pack/Mirror copies per axis", k, 2e4 * n_tiled);  // as for 'Pack/Number of spheres'
      SpherePack tiled;
      ContactMemoryMap tiled_memory;
      const MirrorTilingReport r = mirror_tiling(pack, memory, k, tiled, tiled_memory);
      if (verbose)
        std::cerr << "pscreep aggregate: mirror tiling " << k << "^3 of " << pack.size() << " spheres: " << tiled.size()
                  << " spheres, " << r.interior_wall_memories << " wall contacts became mirror-pair contacts\n";
      pack = std::move(tiled);
      memory = std::move(tiled_memory);
    }

    void scale_pack(double s, SpherePack &pack, ContactMemoryMap &memory)
    {
      if (s == 1.) return;
      pack.scale(s);
      memory.scale(s);
    }

    /// Contacts whose a or mean stress lie outside the calibrated ranges, at the start of the
    /// creep (or of the resumed part) and at its end.
    nlohmann::json creep_validity_json(const RateLaw &rate_law, const std::vector<std::string> &conditions_outside,
                                       std::size_t outside_initial, std::size_t outside_final)
    {
      if (outside_initial + outside_final > 0)
        std::cerr << "pscreep aggregate: warning: " << outside_initial << " contacts at the start and " << outside_final
                  << " at the end lie outside the calibrated ranges of a or mean stress\n";
      return {{"ranges_known", rate_law.validity.known},
              {"conditions_outside", conditions_outside},
              {"contacts_outside_at_start", outside_initial},
              {"contacts_outside_at_end", outside_final}};
    }

    void write_compaction_table(HDF5File &h5, const std::vector<CompactionRecord> &records)
    {
      std::vector<double> p, phi, L, nc, z, znr, nr, agg, agg_s, agw, agw_s, N, N_s, px, py, pz;
      for (const auto &r : records)
        {
          const PackStatistics &s = r.statistics;
          p.push_back(r.target_pressure);
          phi.push_back(s.porosity);
          L.insert(L.end(), {s.box[0], s.box[1], s.box[2]});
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
      h5.write_matrix(g + "box_lengths", L, records.size(), 3, "m");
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
      explicit AggregateCommand(bool over_the_ranks) : over_the_ranks_(over_the_ranks) {}
      std::string name() const override { return "aggregate"; }
      std::string summary() const override
      {
        return "sphere packs: preparation, dry isostatic compaction, pressure-solution creep";
      }
      /// Under mpirun: the pack spread over the ranks (docs/distributed.md).
      bool runs_in_parallel() const override { return true; }
      bool starts_mpi() const override { return false; }
      bool supports_resume() const override { return true; }
      std::vector<std::string> resume_continuations() const override { return continuations; }

      void declare_parameters(ParameterHandler &prm) override { in_.add_parameters(prm); }

      int run(ParameterHandler &prm, const CommandOptions &options) override
      {
        // 1. Validate everything before the output directory is touched.
        in_.validate();
        set_thread_count(in_.equilibrium.threads);
        const ContactLaw law = in_.law();
        const auto rate_law = create_rate_law(in_.rate_law);
        geometry_ = run_flat_geometry(in_.flat_geometry, rate_law->flat_geometry, rate_law->source);
        const std::string key = parameters_key(prm, continuations);
        const std::string checkpoint = checkpoint_file(options, key);
        const unsigned int ranks = over_the_ranks_ ? mpi_ranks() : 1;
        // Under several ranks every rank runs the same algorithm on the same whole pack and only
        // the equilibria are spread (docs/distributed.md); rank 0 alone writes and reports.
        const bool writer = ranks == 1 || dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
        SpherePack pack;
        ContactMemoryMap memory;
        if (checkpoint.empty())
          {
            if (!in_.pack_file.empty())
              {
                read_prepared_pack(in_.pack_file, pack, memory);
                tile_pack(in_.mirror_copies, pack, memory, writer);
              }
            else pack = generate_random_pack(in_.pack);
          }

        // A calibrated law outside its ranges: refused here, or warned about (as the chain does).
        // The grain radius compared is the pack's mean radius (the FEM's R).
        const double mean_radius =
          (pack.size() > 0 ? pack.mean_radius() : in_.pack.mean_radius) * in_.grain_size_scaling;
        const auto conditions_outside =
          in_.task == "creep"
            ? check_rate_law_validity(*rate_law, in_.creep.temperature, in_.creep.retardation, mean_radius, writer)
            : std::vector<std::string>();
        if (options.check_only) return 0;
        // Under several ranks rank 0 opens the directory for all (its lock may be taken).
        const RunClaim claim = run_claim(prm, options);
        std::unique_ptr<RunDirectory> out = ranks > 1 ? open_on_rank_zero(options.output_directory, name(), claim)
                                            : writer
                                              ? std::make_unique<RunDirectory>(options.output_directory, name(), claim)
                                              : nullptr;
        if (writer) out->write_parameters(prm, options.resume_notes);
        RunDirectory *writer_out = out.get();
        if (in_.task == "prepare")
          return ranks > 1 ? compact_distributed(law, pack, memory, writer_out) : prepare(law, pack, memory, *out);
        return creep(law, *rate_law, pack, memory, checkpoint, key, conditions_outside, ranks, writer_out);
      }

    private:
      const bool over_the_ranks_;
      AggregateInput in_;
      std::shared_ptr<const FlatGeometry> geometry_;  // of the creep's contacts

      /// The checkpoint a --resume continues from (empty: a new run), made with these parameters.
      std::string checkpoint_file(const CommandOptions &options, const std::string &key) const
      {
        if (options.resume_directory.empty()) return "";
        const std::string checkpoint = (std::filesystem::path(options.resume_directory) / "checkpoint.h5").string();
        if (in_.task != "creep" || !std::filesystem::exists(checkpoint))
          throw InputError("--resume " + options.resume_directory + ": no creep checkpoint there (" + checkpoint + ")");
        require_checkpoint_of(checkpoint, key);
        return checkpoint;
      }

      /// A new creep starts from the prepared pack loaded to p_c; a resumed one from its checkpoint.
      void start_creep(AggregateCreep &creep, const std::string &checkpoint, bool verbose) const
      {
        if (checkpoint.empty())
          {
            creep.setup();
            return;
          }
        creep.restore(checkpoint);
        if (verbose)
          std::cerr << "pscreep aggregate: resuming from " << checkpoint << " at t = " << creep.series().last("time")
                    << " s\n";
      }

      /// snapshot_<name>.h5, and its VTP files at the initial and final states (or at every one).
      void write_creep_snapshot(const RunDirectory &out, const AggregateCreep &creep, const std::string &name) const
      {
        out.write_results(
          [&](HDF5File &h5) {
            write_pack(h5, "/pack", creep.pack(), creep.memory());
            write_contacts(h5, "/pack", creep.contacts());
            h5.write("/time", {creep.series().last("time")}, "s");
          },
          "snapshot_" + name + ".h5");
        if (in_.creep.vtp_snapshots || (in_.write_vtp && (name == "initial" || name == "final")))
          write_vtp(out, name, creep.pack(), creep.contacts());
      }

      void write_creep_results(const RunDirectory &out, const AggregateCreep &creep, const RateLaw &rate_law) const
      {
        out.write_results([&](HDF5File &h5) {
          creep.write_time_series(h5, "/time_series");
          write_pack(h5, "/final", creep.pack(), creep.memory());
          write_contacts(h5, "/final", creep.contacts());
          h5.write_attribute("/", "rate_law", rate_law.description());
          h5.write_attribute("/", "contact_law", in_.normal_law->description());
        });
      }

      /// The creep of the prepared pack (or of a checkpoint's state) on `ranks` ranks; `out`
      /// is null on the ranks that do not write.
      int creep(const ContactLaw &law_unscaled, const RateLaw &rate_law, SpherePack &pack, ContactMemoryMap &memory,
                const std::string &checkpoint, const std::string &key,
                const std::vector<std::string> &conditions_outside, unsigned int ranks, const RunDirectory *out) const
      {
        const auto t0 = std::chrono::steady_clock::now();
        nlohmann::json summary;
        summary["task"] = "creep";
        if (checkpoint.empty() && in_.pack_file.empty())
          summary["preparation"] = prepare_and_save(in_, law_unscaled, ranks, pack, memory, out);
        // The geometry before the scaling: the scaled flats are then those of the cap run bitwise.
        memory.set_flat_geometry(pack, *geometry_);
        if (checkpoint.empty()) scale_pack(in_.grain_size_scaling, pack, memory);
        const ContactLaw law = scaled(law_unscaled, in_.grain_size_scaling);
        const ContactKinetics kinetics = in_.material.kinetics(in_.creep.temperature, in_.creep.retardation);
        AggregateCreep creep(pack, memory, law, equilibrium_solver(law, in_.equilibrium, ranks), rate_law, kinetics,
                             in_.creep, in_.loading);
        start_creep(creep, checkpoint, out != nullptr);
        if (out)
          std::cerr << "pscreep aggregate: creep of " << creep.pack().size()
                    << " spheres at p_c = " << in_.creep.confining_pressure << " Pa ("
                    << loading_path_name(in_.loading.path) << " path), T = " << in_.creep.temperature
                    << " K, f_r = " << in_.creep.retardation << "; " << rate_law.description() << "; flat geometry "
                    << geometry_->description() << (ranks > 1 ? "; on " + std::to_string(ranks) + " MPI ranks" : "")
                    << "\n";
        // The run's facts from before the creep travel in its checkpoints.
        nlohmann::json record = creep.run_record();
        if (!creep.resumed())
          {
            record = {{"contacts_outside_at_start", contacts_outside(rate_law, creep.contacts())}};
            if (summary.contains("preparation")) record["preparation"] = summary["preparation"];
          }
        else if (record.contains("preparation")) summary["preparation"] = record["preparation"];
        creep.set_run_record(key, record);
        const std::size_t outside_initial = record.value("contacts_outside_at_start", std::size_t(0));
        const auto t1 = std::chrono::steady_clock::now();
        std::optional<ProgressReporter> progress;
        if (out) progress.emplace("aggregate creep");
        creep.run(out ? out->file("checkpoint.h5") : "", progress ? &*progress : nullptr, [&](const std::string &name) {
          if (out) write_creep_snapshot(*out, creep, name);
        });
        const double creep_seconds = seconds_since(t1);
        if (!out) return 0;
        write_creep_results(*out, creep, rate_law);
        if (ranks > 1) summary["mpi_ranks"] = ranks;

        summary.update(creep.summary());
        summary["n_spheres"] = creep.pack().size();
        summary["boundary"] = boundary_name(creep.pack().boundary);
        summary["threads"] = thread_count();
        summary["grain_size_scaling"] = in_.grain_size_scaling;
        summary["flat_geometry"] = geometry_->description();
        summary["contact_law"] = in_.normal_law->description();
        summary["seconds"] = {{"total", seconds_since(t0)}, {"creep", creep_seconds}};
        summary["rate_law_validity"] = creep_validity_json(rate_law, conditions_outside, outside_initial,
                                                           contacts_outside(rate_law, creep.contacts()));
        summary["units"] = {{"time", "s"},
                            {"pressure", "Pa"},
                            {"box_side", "m"},
                            {"box_lengths", "m"},
                            {"a", "m"},
                            {"N", "N"},
                            {"porosity", "1"},
                            {"strain", "1 (axial: 1 - L_z/L_z0)"},
                            {"strain_per_axis", "1"},
                            {"volumetric_strain", "1"},
                            {"stress_per_axis", "Pa"},
                            {"K0", "1"},
                            {"seconds", "s (wall time)"}};
        out->write_summary(summary);
        std::cerr << "pscreep aggregate: " << creep.summary()["steps"] << " steps, stopped by " << creep.stop_reason()
                  << " at t = " << creep.series().last("time") << " s, porosity " << creep.series().last("porosity")
                  << "; results in " << out->directory() << "/\n";
        return 0;
      }

      /// The prepared pack of a dry compaction: generated and prepared (then saved), tiled
      /// (then saved) or as loaded; returns the summary's preparation entries.
      nlohmann::json ready_prepared_pack(const ContactLaw &law_unscaled, unsigned int ranks, SpherePack &pack,
                                         ContactMemoryMap &memory, const RunDirectory *out) const
      {
        nlohmann::json summary;
        const auto t0 = std::chrono::steady_clock::now();
        if (in_.pack_file.empty())
          {
            summary["preparation"] = prepare_and_save(in_, law_unscaled, ranks, pack, memory, out);
            summary["preparation"]["seconds"] = seconds_since(t0);
            if (out) summary["prepared_pack_file"] = out->file("prepared_pack.h5");
          }
        else if (in_.mirror_copies > 1)  // the tiled pack, loadable by later runs
          {
            if (out)
              {
                save_prepared_pack(pack, memory, *out);
                summary["prepared_pack_file"] = out->file("prepared_pack.h5");
              }
            summary["mirror_tiling"] = {{"source", in_.pack_file}, {"copies_per_axis", in_.mirror_copies}};
          }
        else summary["prepared_pack_file"] = in_.pack_file;
        return summary;
      }

      /// results.h5 (the compaction table, the prepared and compacted packs) and summary.json.
      void write_compaction(const RunDirectory &out, nlohmann::json &summary,
                            const std::vector<CompactionRecord> &records, const SpherePack &prepared,
                            const SpherePack &pack, const ContactMemoryMap &memory, const ContactLaw &law,
                            double prepared_seconds, double compaction_seconds) const
      {
        summary["contact_law"] = in_.normal_law->description();
        out.write_results([&](HDF5File &h5) {
          h5.write_attribute("/", "contact_law", in_.normal_law->description());
          write_compaction_table(h5, records);
          write_snapshot(out, h5, "prepared", prepared, memory, law, in_.write_vtp);
          write_snapshot(out, h5, "compacted", pack, memory, law, in_.write_vtp);
        });
        nlohmann::json table = nlohmann::json::array();
        unsigned long fire = 0;
        for (const auto &r : records)
          {
            table.push_back(r.to_json());
            fire += r.equilibrium.relaxation_iterations;
          }
        summary["dry_compaction"] = table;
        summary["n_spheres"] = pack.size();
        summary["boundary"] = boundary_name(pack.boundary);
        summary["threads"] = thread_count();
        summary["grain_size_scaling"] = in_.grain_size_scaling;
        summary["seconds"] = {{"preparation", prepared_seconds}, {"compaction", compaction_seconds}};
        summary["relaxation_iterations_compaction"] = fire;
        summary["units"] = {{"pressure", "Pa"}, {"box_side", "m"}, {"box_lengths", "m"},        {"a", "m"},
                            {"N", "N"},         {"porosity", "1"}, {"seconds", "s (wall time)"}};
        out.write_summary(summary);
        std::cerr << "pscreep aggregate: prepared in " << prepared_seconds << " s, compacted in " << compaction_seconds
                  << " s; results in " << out.directory() << "/\n";
      }

      int prepare(const ContactLaw &law_unscaled, SpherePack &pack, ContactMemoryMap &memory,
                  const RunDirectory &out) const
      {
        const auto t0 = std::chrono::steady_clock::now();
        nlohmann::json summary = ready_prepared_pack(law_unscaled, 1, pack, memory, &out);
        summary["task"] = "prepare";
        scale_pack(in_.grain_size_scaling, pack, memory);
        const ContactLaw law = scaled(law_unscaled, in_.grain_size_scaling);
        const double prepared_seconds = seconds_since(t0);
        const SpherePack prepared = pack;

        QuasiStaticEquilibrium eq(law, in_.equilibrium);
        const auto t1 = std::chrono::steady_clock::now();
        const auto records = dry_compaction(pack, memory, eq, in_.compaction, true, in_.loading);
        const double compaction_seconds = seconds_since(t1);
        summary["equilibrium_iterations_compaction"] = eq.total_iterations();
        summary["linear_solver"] = eq.linear_solver_name(PackEnergy::n_dofs(pack, true), pack.periodic());
        write_compaction(out, summary, records, prepared, pack, memory, law, prepared_seconds, compaction_seconds);
        return 0;
      }

      /// The preparation (unless a prepared pack is loaded) and the dry compaction over the MPI
      /// ranks (docs/distributed.md): every rank holds the pack, each solves its slab, rank 0
      /// writes the outputs (`out` elsewhere null).
      int compact_distributed(const ContactLaw &law_unscaled, SpherePack &pack, ContactMemoryMap &memory,
                              const RunDirectory *out) const
      {
        const auto t0 = std::chrono::steady_clock::now();
        nlohmann::json summary =
          ready_prepared_pack(law_unscaled, dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD), pack, memory, out);
        summary["task"] = "prepare";
        scale_pack(in_.grain_size_scaling, pack, memory);
        const ContactLaw law = scaled(law_unscaled, in_.grain_size_scaling);
        const double prepared_seconds = seconds_since(t0);
        const SpherePack prepared = pack;

        DistributedEquilibrium eq(MPI_COMM_WORLD, law, in_.equilibrium);
        const auto t1 = std::chrono::steady_clock::now();
        const auto records = dry_compaction(pack, memory, law, eq, in_.compaction, out != nullptr, in_.loading);
        const double compaction_seconds = seconds_since(t1);
        if (!out) return 0;
        const auto &c = eq.counters();
        summary["mpi_ranks"] = dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
        summary["equilibrium_iterations_compaction"] = c.newton_iterations;
        summary["linear_solver"] = eq.linear_solver_description();
        summary["krylov_iterations_compaction"] = c.krylov_iterations;
        const auto &m = c.communication;
        summary["communication_compaction"] = {{"rank", 0},
                                               {"ghost_updates", m.ghost_updates},
                                               {"ghost_values", m.ghost_values},
                                               {"reductions", m.reductions},
                                               {"block_gathers", m.block_gathers},
                                               {"block_values", m.block_values},
                                               {"ghost_selections", m.ghost_selections},
                                               {"ghosts_selected", m.ghosts_selected},
                                               {"units", "counts; values are doubles received by rank 0"}};
        summary["preconditioner_setups_compaction"] = c.preconditioners;
        write_compaction(*out, summary, records, prepared, pack, memory, law, prepared_seconds, compaction_seconds);
        return 0;
      }
    };
  }  // namespace

  std::unique_ptr<Command> make_aggregate_command(bool over_the_ranks)
  {
    return std::make_unique<AggregateCommand>(over_the_ranks);
  }
}  // namespace pscreep::aggregate_dem
