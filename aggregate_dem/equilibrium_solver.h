// What the preparation and the dry compaction ask of an equilibrium solver. Two solvers
// implement it: QuasiStaticEquilibrium (one process) and DistributedEquilibrium (one pack over
// MPI ranks); CreepEquilibrium adds what a creep run needs.
#pragma once

#include "contacts.h"

#include <functional>
#include <memory>

namespace pscreep::aggregate_dem
{
  struct EquilibriumReport;

  class EquilibriumSolver
  {
  public:
    virtual ~EquilibriumSolver() = default;

    /// The box lengths that stress control moves (all_axes(): the isostatic cube, the
    /// default). InputError from a solver that moves only the cube.
    virtual void set_box_axes(const BoxAxes &axes) = 0;
    /// N: the largest unbalanced force a converged solve leaves on a sphere or the box.
    virtual double force_tolerance() const = 0;
    /// Moves the spheres and the box unknown to equilibrium under the confining pressure p_c
    /// (on the axes of set_box_axes: their mean normal stress equals p_c).
    virtual EquilibriumReport solve_stress_controlled(SpherePack &pack, const ContactMemoryMap &memory,
                                                      double confining_pressure) = 0;
    /// FIRE alone, under strain control, to `force_target` within `max_iterations` (loose
    /// states that need not be exact equilibria). Returns the state reached.
    virtual EquilibriumReport relax_strain_controlled(SpherePack &pack, const ContactMemoryMap &memory,
                                                      double force_target, unsigned int max_iterations) = 0;
  };

  /// Makes the solver of a contact law (the preparation changes its law between steps).
  using EquilibriumSolverFactory = std::function<std::unique_ptr<EquilibriumSolver>(const ContactLaw &)>;
}  // namespace pscreep::aggregate_dem
