// What a creep run (AggregateCreep) asks of an equilibrium solver: stress-controlled solves
// (the loading to p_c), and the solves of the integrator's stages, which all start from the
// last accepted state (the "reference") so that a stage depends only on its inputs (bitwise
// restarts). Two solvers implement it: QuasiStaticEquilibrium (one process; predictor, chord
// steps, local corrections, Newton) and DistributedEquilibrium (one pack over MPI ranks;
// Newton from the reference, FIRE if that fails).
#pragma once

#include "equilibrium_solver.h"

#include <string>
#include <utility>
#include <vector>

namespace pscreep::aggregate_dem
{
  class CreepEquilibrium : public EquilibriumSolver
  {
  public:
    /// Keeps the equilibrium (`pack`, `memory`) at p_c as the start of later stage solves.
    virtual void set_reference_state(const SpherePack &pack, const ContactMemoryMap &memory,
                                     double confining_pressure) = 0;
    /// The equilibrium for `memory` (a changed dissolution state) at the reference's p_c,
    /// starting from the reference pack strained affinely by `strain` (per axis: the held box
    /// lengths of a loading path follow it).
    virtual EquilibriumReport solve_from_reference(SpherePack &pack, const ContactMemoryMap &memory,
                                                   const Eigen::Vector3d &strain) = 0;
    /// The same, unstrained.
    EquilibriumReport solve_from_reference(SpherePack &pack, const ContactMemoryMap &memory);

    /// The work done since construction, by name in a fixed order: summary.json reports
    /// them, and a checkpoint keeps them so that a resumed run continues the counts.
    using WorkCounters = std::vector<std::pair<std::string, unsigned long>>;
    virtual WorkCounters work_counters() const = 0;
    /// Continues the counts of an interrupted run: `values` in the order of work_counters().
    virtual void restore_work_counters(const std::vector<unsigned long> &values) = 0;
  };
}  // namespace pscreep::aggregate_dem
