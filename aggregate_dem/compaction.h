// Dry compaction of a prepared (stress-free) pack: stress-controlled equilibrium at each
// pressure of a list, in order, each from the previous state, on a loading path (isostatic
// by default; loading_path.h). Pressure 0 records the stress-free pack itself (under p = 0 the
// box is not determined by equilibrium).
// 'Initial strain' eps > 0 contracts the pack affinely by eps (centres and box times 1 - eps)
// before the first equilibrium: every flat is then loaded, the start of a Newton solve.
#pragma once

#include "equilibrium.h"
#include "loading_path.h"
#include "pack_statistics.h"

#include "../common/parameters.h"

#include <functional>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace pscreep::aggregate_dem
{
  /// Section "Compaction".
  struct CompactionParameters
  {
    NumberList pressures{"0, 40e6, 80e6, 120e6"};  // Pa, ascending, >= 0
    double initial_strain = 0.;                    // affine isotropic contraction before the first equilibrium
    void add_parameters(dealii::ParameterHandler &prm);
    void validate() const;
  };

  struct CompactionRecord
  {
    double target_pressure = 0.;  // Pa
    EquilibriumReport equilibrium;
    PackStatistics statistics;
    nlohmann::json to_json() const;
  };

  /// Compacts `pack` in place (it ends at the last pressure).
  std::vector<CompactionRecord> dry_compaction(SpherePack &pack, const ContactMemoryMap &memory,
                                               QuasiStaticEquilibrium &equilibrium,
                                               const CompactionParameters &settings, bool verbose = false,
                                               const LoadingParameters &loading = {});
  /// The same with any solver (serial or distributed) of the contact law `law`.
  std::vector<CompactionRecord> dry_compaction(SpherePack &pack, const ContactMemoryMap &memory, const ContactLaw &law,
                                               EquilibriumSolver &solver, const CompactionParameters &settings,
                                               bool verbose = false, const LoadingParameters &loading = {});
}  // namespace pscreep::aggregate_dem
