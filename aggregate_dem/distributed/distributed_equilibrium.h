// Quasi-static equilibrium of one pack spread over the ranks of an MPI communicator
// (docs/distributed.md): the algorithm of QuasiStaticEquilibrium (FIRE to the handover force,
// then Newton with a capped step and a backtracking line search, FIRE again if Newton does not
// converge within its budget) on a DistributedPack. Newton's linear system is gathered on
// every rank and solved there by the serial solver (GatheredNewtonSystem), so that the whole
// solve has the same bits for any number of ranks; 'Distributed linear solver = multigrid'
// takes distributed CG with algebraic multigrid instead (AmgConjugateGradient; under stress
// control the box side L is eliminated by its Schur complement), whose round-off follows the
// partition.
//
// The pack goes in and comes out whole on every rank (every rank passes the same pack); during
// the solve each rank holds only its slab and ghosts (and, with the gathered solve, the
// whole Newton system).
//
// Creep stages (CreepEquilibrium) start from the reference state with Newton (its first step is
// the first-order predictor of the serial path); if Newton has not converged within 'Newton
// iterations after relaxation', its iterates are dropped and the stage is solved from the
// reference as a loading step (FIRE, then Newton).
#pragma once

#include "distributed_energy.h"
#include "gathered_system.h"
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
    void set_box_axes(const BoxAxes &axes) override;
    EquilibriumReport solve_stress_controlled(SpherePack &pack, const ContactMemoryMap &memory,
                                              double confining_pressure) override;
    EquilibriumReport relax_strain_controlled(SpherePack &pack, const ContactMemoryMap &memory, double force_target,
                                              unsigned int max_iterations) override;
    void set_reference_state(const SpherePack &pack, const ContactMemoryMap &memory,
                             double confining_pressure) override;
    EquilibriumReport solve_from_reference(SpherePack &pack, const ContactMemoryMap &memory,
                                           const Eigen::Vector3d &strain) override;
    using CreepEquilibrium::solve_from_reference;
    double force_tolerance() const override { return settings_.force_tolerance; }

    const ContactLaw &law() const { return law_; }
    /// Newton's linear solver, for summary.json.
    std::string linear_solver_description() const;
    /// Work since construction.
    struct Counters
    {
      unsigned long newton_iterations = 0, relaxation_iterations = 0;
      unsigned long preconditioners = 0;             // factorisations or multigrid set-ups (per iteration and shift)
      unsigned long krylov_iterations = 0;           // linear iterations, all solves (1 per direct solve)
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
    BoxAxes axes_ = all_axes();
    Counters counters_;
    AmgConjugateGradient krylov_;
    GatheredNewtonSystem gathered_;
    double last_shift_ = 0.;  // of the multigrid path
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
    /// resumes from the start, so that its path does not depend on the Newton solver).
    bool newton_or_undo(DistributedEnergy &energy, bool stress, double p_c, EquilibriumReport &report,
                        unsigned int budget);
    /// Newton to convergence (true); with a `budget` > 0 false once it is spent or the line
    /// search fails, without one those throw ConvergenceError.
    bool newton(DistributedEnergy &energy, bool stress, double p_c, EquilibriumReport &report, unsigned int budget);
    bool converged(const DistributedEnergy &energy, const Eigen::VectorXd &g, bool stress,
                   EquilibriumReport &report) const;
    /// -(H + mu I)^-1 g with the solver of 'Distributed linear solver'; returns g . step.
    double newton_direction(DistributedEnergy &energy, bool stress, double p_c, const Eigen::VectorXd &g,
                            Eigen::VectorXd &step, EquilibriumReport &report);
    /// The gathered system solved on every rank (the same bits for any number of ranks).
    double gathered_direction(DistributedEnergy &energy, bool stress, double p_c, const Eigen::VectorXd &g,
                              Eigen::VectorXd &step, EquilibriumReport &report);
    /// Multigrid CG, mu grown from 0 (or the last shift) until CG meets no negative curvature
    /// and the step is a descent direction.
    double multigrid_direction(DistributedEnergy &energy, bool stress, double p_c, const Eigen::VectorXd &g,
                               Eigen::VectorXd &step, EquilibriumReport &report);
    void reset_shift();
    /// The step of (H + mu I) for gradient g; false if indefinite.
    bool shifted_step(DistributedEnergy &energy, bool stress, double p_c, double mu, const Eigen::VectorXd &g,
                      Eigen::VectorXd &step);
    /// Scales `step` to the largest move; returns the factor.
    double limit_step(const DistributedPack &pack, bool stress, Eigen::VectorXd &step) const;
    /// Backtracking along `step`, whose directional derivative is `slope`.
    bool line_search(DistributedEnergy &energy, bool stress, double p_c, const Eigen::VectorXd &step, double slope,
                     double energy_value);
    double handover_force(const DistributedEnergy &energy, bool stress, double p_c) const;
  };
}  // namespace pscreep::aggregate_dem
