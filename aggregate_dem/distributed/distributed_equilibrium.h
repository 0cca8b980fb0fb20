// Quasi-static equilibrium of one pack spread over the ranks of an MPI communicator
// (docs/distributed.md): the algorithm of QuasiStaticEquilibrium (FIRE to the handover force,
// then Newton with a capped step and a backtracking line search, FIRE again if Newton does not
// converge within its budget) on a DistributedPack. Newton's linear solve is distributed CG
// with algebraic multigrid (AmgConjugateGradient) on the sphere block of the Hessian; under
// stress control the box side L is eliminated by its Schur complement (two solves with one
// preconditioner), which keeps the one dense-ish row of L out of the multigrid.
//
// The pack goes in and comes out whole on every rank (every rank passes the same pack); during
// the solve each rank holds only its slab and ghosts.
//
// Creep stages (CreepEquilibrium) start from the reference state with Newton (its first step is
// the first-order predictor of the serial path); if Newton has not converged within 'Newton
// iterations after relaxation', its iterates are dropped and the stage is solved from the
// reference as a loading step (FIRE, then Newton).
#pragma once

#include "distributed_energy.h"
#include "krylov_solver.h"

#include "../creep_equilibrium.h"
#include "../equilibrium.h"

#include <optional>

namespace pscreep::aggregate_dem
{
  class DistributedEquilibrium : public CreepEquilibrium
  {
  public:
    DistributedEquilibrium(MPI_Comm comm, const ContactLaw &law, const EquilibriumParameters &settings);

    EquilibriumReport solve_strain_controlled(SpherePack &pack, const ContactMemoryMap &memory);
    EquilibriumReport solve_stress_controlled(SpherePack &pack, const ContactMemoryMap &memory,
                                              double confining_pressure) override;
    EquilibriumReport relax_strain_controlled(SpherePack &pack, const ContactMemoryMap &memory, double force_target,
                                              unsigned int max_iterations) override;
    void set_reference_state(const SpherePack &pack, const ContactMemoryMap &memory,
                             double confining_pressure) override;
    EquilibriumReport solve_from_reference(SpherePack &pack, const ContactMemoryMap &memory) override;

    const ContactLaw &law() const { return law_; }
    /// Work since construction.
    struct Counters
    {
      unsigned long newton_iterations = 0, relaxation_iterations = 0;
      unsigned long preconditioners = 0;             // multigrid set-ups (one per Newton iteration and shift)
      unsigned long krylov_iterations = 0;           // CG iterations, all solves
      unsigned long stages_by_newton = 0;            // creep stages converged by Newton from the reference
      unsigned long stages_relaxed = 0;              // creep stages that needed FIRE
      DistributedPack::Communication communication;  // of this rank, all solves
    };
    const Counters &counters() const { return counters_; }
    WorkCounters work_counters() const override;
    void restore_work_counters(const std::vector<unsigned long> &values) override;

  private:
    MPI_Comm comm_;
    ContactLaw law_;
    EquilibriumParameters settings_;
    Counters counters_;
    AmgConjugateGradient krylov_;
    double last_shift_ = 0.;
    struct Reference
    {
      SpherePack pack;
      double p_c = 0.;
    };
    std::optional<Reference> reference_;
    std::optional<SolveProgress> progress_;  // of the current solve; printed by the first rank

    /// A new progress clock for a solve of `pack`.
    void start_progress(const SpherePack &pack);

    /// Newton first for up to `newton_first` iterations (0: FIRE first); if it does not
    /// converge, from `pack` again by FIRE, then Newton.
    EquilibriumReport solve(SpherePack &pack, const ContactMemoryMap &memory, bool stress, double p_c,
                            unsigned int newton_first);
    /// The wall pressure and box side of the solved state into `report`, the pack gathered into
    /// `pack`, the slab's messages counted.
    void finish(DistributedPack &slab, DistributedEnergy &energy, SpherePack &pack, EquilibriumReport &report);
    void relax_then_newton(DistributedEnergy &energy, bool stress, double p_c, EquilibriumReport &report);
    /// Newton within `budget`; if it does not converge, its iterates are undone (FIRE then
    /// resumes from the start: Newton's multigrid steps follow the partition, FIRE's path must not).
    bool newton_or_undo(DistributedEnergy &energy, bool stress, double p_c, EquilibriumReport &report,
                        unsigned int budget);
    /// Newton to convergence (true); with a `budget` > 0 false once it is spent or the line
    /// search fails, without one those throw ConvergenceError.
    bool newton(DistributedEnergy &energy, bool stress, double p_c, EquilibriumReport &report, unsigned int budget);
    bool converged(const DistributedEnergy &energy, const Eigen::VectorXd &g, bool stress,
                   EquilibriumReport &report) const;
    /// -(H + mu I)^-1 g, mu grown from 0 (or the last shift) until CG meets no negative curvature
    /// and the step is a descent direction.
    void newton_direction(DistributedEnergy &energy, bool stress, double p_c, const Eigen::VectorXd &g,
                          Eigen::VectorXd &step, EquilibriumReport &report);
    /// The step of (H + mu I) for gradient g; false if indefinite.
    bool shifted_step(DistributedEnergy &energy, bool stress, double p_c, double mu, const Eigen::VectorXd &g,
                      Eigen::VectorXd &step);
    void limit_step(const DistributedPack &pack, bool stress, Eigen::VectorXd &step) const;
    bool line_search(DistributedEnergy &energy, bool stress, double p_c, const Eigen::VectorXd &g,
                     const Eigen::VectorXd &step, double energy_value);
    double handover_force(const DistributedEnergy &energy, bool stress, double p_c) const;
  };
}  // namespace pscreep::aggregate_dem
