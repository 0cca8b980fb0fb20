#include "compaction.h"

#include "../common/input_error.h"
#include "../common/parameters.h"
#include "../common/physical_ranges.h"

#include <deal.II/base/parameter_handler.h>

#include <iostream>

namespace pscreep::aggregate_dem
{
  void CompactionParameters::add_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Compaction");
    add_parameter(prm, "Pressures", pressures, "Pa",
                  "Confining pressures of the dry compaction, ascending, >= 0 (0: the stress-free prepared "
                  "pack); on the oedometric path sigma_v, on the triaxial path sigma_3 (Loading/Path).",
                  dealii::Patterns::Anything());
    add_parameter(prm, "Initial strain", initial_strain, "-",
                  "eps: before the first pressure the pack is contracted affinely by eps (centres and box "
                  "times 1 - eps; the wall pressure this causes is printed); 0: none.",
                  dealii::Patterns::Double());
    prm.leave_subsection();
  }

  void CompactionParameters::validate() const
  {
    pressures.check("Compaction/Pressures");
    for (std::size_t k = 0; k < pressures.size(); ++k)
      {
        if (!(pressures[k] >= 0.)) throw_out_of_range("Compaction/Pressures", pressures[k], ">= 0 Pa");
        if (pressures[k] > 0.) require_pressure("Compaction/Pressures", pressures[k]);
        if (k > 0 && !(pressures[k] > pressures[k - 1]))
          throw_out_of_range("Compaction/Pressures", pressures[k], "ascending (each larger than the one before)");
      }
    if (!(initial_strain >= 0. && initial_strain < 0.01))
      throw_out_of_range("Compaction/Initial strain", initial_strain, "in [0, 0.01)");
    if (initial_strain > 0. && !(pressures.size() > 0 && pressures[0] > 0.))
      throw_out_of_range("Compaction/Initial strain", initial_strain,
                         "0 unless the first of 'Compaction/Pressures' is > 0 (p = 0 records the stress-free pack)");
  }

  nlohmann::json CompactionRecord::to_json() const
  {
    nlohmann::json j = statistics.to_json();
    j["target_pressure"] = target_pressure;
    j["equilibrium_iterations"] = equilibrium.iterations;
    j["relaxation_iterations"] = equilibrium.relaxation_iterations;
    j["max_unbalanced_force"] = equilibrium.max_unbalanced_force;
    j["pressure_error"] = equilibrium.pressure_error;
    return j;
  }

  std::vector<CompactionRecord> dry_compaction(SpherePack &pack, const ContactMemoryMap &memory,
                                               QuasiStaticEquilibrium &equilibrium,
                                               const CompactionParameters &settings, bool verbose,
                                               const LoadingParameters &loading)
  {
    return dry_compaction(pack, memory, equilibrium.law(), equilibrium, settings, verbose, loading);
  }

  std::vector<CompactionRecord> dry_compaction(SpherePack &pack, const ContactMemoryMap &memory, const ContactLaw &law,
                                               EquilibriumSolver &solver, const CompactionParameters &settings,
                                               bool verbose, const LoadingParameters &loading)
  {
    settings.validate();
    loading.validate();
    solver.set_box_axes(loading.loading_axes());
    std::vector<CompactionRecord> records;
    if (settings.initial_strain > 0.)
      {
        pack.strain_affinely(1. - settings.initial_strain);
        if (verbose)
          std::cerr << "pscreep aggregate: initial strain " << settings.initial_strain << ": wall pressure "
                    << pack_statistics(pack, memory, find_contacts(pack, memory, law)).pressure << " Pa\n";
      }
    for (double p : settings.pressures)
      {
        CompactionRecord r;
        r.target_pressure = p;
        if (p > 0.) r.equilibrium = stress_controlled_on_path(loading, solver, pack, memory, p);
        else
          {
            r.equilibrium.box_side = pack.box[0];
            r.equilibrium.box = pack.box;
          }
        r.statistics = pack_statistics(pack, memory, find_contacts(pack, memory, law));
        if (verbose)
          std::cerr << "pscreep aggregate: dry compaction p_c = " << p << " Pa: porosity " << r.statistics.porosity
                    << ", Z = " << r.statistics.coordination << ", " << r.equilibrium.iterations << " iterations\n";
        records.push_back(r);
      }
    return records;
  }
}  // namespace pscreep::aggregate_dem
