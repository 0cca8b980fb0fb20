// Quasi-static mechanical equilibrium of a frictionless sphere pack (docs/aggregate_dem.md). The contact forces
// derive from a potential, so equilibrium is a minimum of
//   strain control (box side L given):          U(x)
//   stress control (isostatic cube, p_c given): U(x, L) + p_c L^3   (L is an unknown)
//   (on the other loading paths the box unknown moves some axes only: set_box_axes, pack_energy.h)
// (PackEnergy). A solve runs, each step only when it is needed:
//   1. FIRE relaxation to a modest force (or first a few Newton iterations, if asked for);
//   2. Newton on the sparse Hessian (NewtonLinearSolver: CHOLMOD, LDL^T or PCG), shifted by
//      mu I where it is indefinite (Levenberg-Marquardt), with a capped step and a
//      backtracking line search on the energy.
// For creep stages, a reference state keeps its factorised Hessian: the stage starts with the
// first-order predictor dx = -H0^-1 g (g: the force imbalance the dissolution caused) and chord
// steps with the same factorisation; when they stall (a contact opened or closed, a sphere
// buckled), Newton on the neighbourhood of the largest forces alone (LocalEquilibrium), then
// chord steps again; Newton on the whole pack takes over only if that fails too.
#pragma once

#include "creep_equilibrium.h"
#include "fire_relaxation.h"
#include "linear_solver.h"
#include "local_equilibrium.h"
#include "pack_energy.h"

#include "../common/progress.h"

#include <memory>
#include <optional>
#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace pscreep::aggregate_dem
{
  /// Section "Equilibrium".
  struct EquilibriumParameters
  {
    double force_tolerance = 1e-6;                    // N: max unbalanced force per sphere (and on the box)
    unsigned int max_iterations = 1000;               // Newton iterations per solve
    double skin = 0.1;                                // Verlet skin of the neighbour list, in mean radii
    double max_displacement = 0.25;                   // largest move of a sphere per Newton step, in min radii
    bool relaxation = true;                           // FIRE when Newton does not converge within newton_budget
    unsigned int newton_budget = 0;                   // Newton iterations tried before FIRE (0: FIRE first)
    double handover = 1e-3;                           // FIRE hands over to Newton below handover * p r_mean^2
    unsigned int newton_budget_after_relaxation = 8;  // then FIRE resumes to a tenth of the force
    unsigned int max_relaxation_iterations = 200000;
    double relaxation_time_step = 0.7;  // FIRE's largest time step (FireParameters::dt_max)
    unsigned int chord_steps = 4;       // chord steps with the reference factorisation (creep)
    // Local equilibria when chord steps stall (creep). A late round costs a few hundredths of a
    // full factorisation at 1e4 spheres; stages after a small creep step crawl to the tolerance
    // at 10-20 % per round, and 20 rounds sent 15 of 37 such stages to Newton
    // (docs/performance.md, "The round budget of local corrections").
    unsigned int local_corrections = 60;
    unsigned int local_layers = 2;  // neighbour layers around the largest forces
    // Newton iterations of a creep stage after its chord steps stalled, before FIRE relaxes the
    // stage as `solve` does (a stage that rearranges: Newton alone ran 989 iterations, 470 s,
    // in a 1e4-sphere run and failed; docs/measurements/study.md).
    unsigned int stage_newton_budget = 100;
    LinearSolverParameters linear_solver;
    // Newton's linear solve over several ranks: "gathered" (the whole system solved by
    // `linear_solver` on every rank: the same bits for any number of ranks) or "multigrid"
    // (distributed CG + algebraic multigrid: round-off that follows the partition).
    std::string distributed_solver = "gathered";
    unsigned int threads = 0;        // for set_thread_count (0: all cores)
    double progress_interval = 10.;  // s of wall time between progress lines within one solve (0: none)

    void add_parameters(dealii::ParameterHandler &prm);
    void validate() const;
    /// FIRE's settings: the largest time step from `relaxation_time_step`, the rest defaults.
    FireParameters fire() const;
  };

  /// What every equilibrium solve reports.
  struct EquilibriumReport
  {
    bool stress_controlled = false;
    unsigned int iterations = 0;             // Newton and chord iterations (linear solves)
    unsigned int relaxation_iterations = 0;  // FIRE iterations
    unsigned int factorizations = 0;
    unsigned int local_factorizations = 0;          // of the small Hessians of local corrections
    unsigned int shifted_steps = 0;                 // steps where the Hessian was indefinite and shifted
    unsigned int relaxation_restarts = 0;           // FIRE resumed because Newton did not converge after it
    double max_unbalanced_force = 0.;               // N, max over spheres of |sum of contact forces|
    double box_force_residual = 0.;                 // N, d(U + p_c L^3)/dL (stress control)
    double box_side = 0.;                           // the box unknown c (the cube's L), m
    Eigen::Vector3d box = Eigen::Vector3d::Zero();  // L_x, L_y, L_z, m
    double target_pressure = 0.;                    // p_c, Pa (stress control)
    double pressure = 0.;                           // (p_x + p_y + p_z)/3, Pa: wall forces, or the virial (periodic)
    Eigen::Vector3d axis_stress = Eigen::Vector3d::Zero();  // p_x, p_y, p_z, Pa
    double box_stress = 0.;      // Pa: the mean normal stress of the moved axes (p_c at stress-controlled equilibrium)
    double pressure_error = 0.;  // |box_stress - p_c| / p_c (stress control)
    std::string describe() const;
    /// The ConvergenceError text of a Newton solve that spent its `iterations` (says what to change).
    std::string not_converged_message(const std::string &solver, unsigned int iterations, double tolerance) const;
  };

  class QuasiStaticEquilibrium : public CreepEquilibrium
  {
  public:
    QuasiStaticEquilibrium(const ContactLaw &law, const EquilibriumParameters &settings);
    ~QuasiStaticEquilibrium() override;

    /// Moves the spheres of `pack` to equilibrium in its box (the lengths fixed).
    EquilibriumReport solve_strain_controlled(SpherePack &pack, const ContactMemoryMap &memory);
    void set_box_axes(const BoxAxes &axes) override;
    double force_tolerance() const override { return settings_.force_tolerance; }
    /// Moves the spheres and the box unknown to equilibrium under the confining pressure p_c.
    EquilibriumReport solve_stress_controlled(SpherePack &pack, const ContactMemoryMap &memory,
                                              double confining_pressure) override;
    /// FIRE alone, under strain control, to `force_target` within `max_iterations` (loose
    /// states that need not be exact equilibria). Returns the state reached.
    EquilibriumReport relax_strain_controlled(SpherePack &pack, const ContactMemoryMap &memory, double force_target,
                                              unsigned int max_iterations) override;

    /// Keeps the factorised Hessian of the equilibrium (`pack`, `memory`) at p_c as the
    /// reference of later stress-controlled solves that start from this pack.
    void set_reference_state(const SpherePack &pack, const ContactMemoryMap &memory,
                             double confining_pressure) override;
    /// The equilibrium for `memory` (a changed dissolution state), starting from the
    /// reference pack (strained by `strain`) with the predictor and chord steps, then Newton
    /// if needed.
    EquilibriumReport solve_from_reference(SpherePack &pack, const ContactMemoryMap &memory,
                                           const Eigen::Vector3d &strain) override;
    using CreepEquilibrium::solve_from_reference;

    const ContactLaw &law() const { return law_; }
    const EquilibriumParameters &settings() const { return settings_; }
    unsigned long total_iterations() const { return total_iterations_; }
    /// Work done since construction (reported in summary.json).
    struct Counters
    {
      unsigned long factorizations = 0;     // of Newton and of the reference states
      unsigned long chord_solves = 0;       // stages converged by predictor + chord steps alone
      unsigned long newton_fallbacks = 0;   // stages where Newton had to finish
      unsigned long local_solves = 0;       // stages converged by chord steps with local corrections
      unsigned long local_corrections = 0;  // local equilibria solved (each a few small factorisations)
    };
    const Counters &counters() const { return counters_; }
    /// The Counters under the names of summary.json, in this order (also that of checkpoints
    /// written before the names were stored).
    static const std::vector<std::string> &work_counter_names();
    WorkCounters work_counters() const override;
    void restore_work_counters(const std::vector<unsigned long> &values) override;
    std::string linear_solver_name(unsigned int n_dofs, bool periodic = false) const;

  private:
    ContactLaw law_;
    EquilibriumParameters settings_;
    unsigned long total_iterations_ = 0;
    Counters counters_;
    PackEnergy energy_;
    std::unique_ptr<NewtonLinearSolver> solver_;
    unsigned long factorized_pattern_ = ~0ul;
    double last_shift_ = 0.;                 // Levenberg-Marquardt memory within one solve
    std::optional<SolveProgress> progress_;  // of the current solve

    /// A new progress clock for a solve of `pack`.
    void start_progress(const SpherePack &pack);

    struct Reference;
    std::unique_ptr<Reference> reference_;
    std::unique_ptr<LocalEquilibrium> local_;

    EquilibriumReport solve(SpherePack &pack, const ContactMemoryMap &memory, bool stress, double p_c);
    /// FIRE to the handover force, then Newton; FIRE again to a tenth of that force whenever
    /// Newton does not converge within its budget.
    void relax_then_newton(SpherePack &pack, const ContactMemoryMap &memory, bool stress, double p_c,
                           EquilibriumReport &report);
    /// Newton iterations to convergence (true). With a `budget` > 0, false once the budget is
    /// spent or the line search fails; without one, those throw ConvergenceError.
    bool newton(SpherePack &pack, const ContactMemoryMap &memory, bool stress, double p_c, EquilibriumReport &report,
                unsigned int budget = 0);
    /// Predictor and chord steps with the reference factorisation; when they stall, a local
    /// equilibrium around the largest forces and chord steps again (up to 'Local corrections'
    /// times). True when converged; `initial`, `reached`: the residual (N) before and after;
    /// `corrected`: local equilibria were solved.
    bool chord(SpherePack &pack, const ContactMemoryMap &memory, EquilibriumReport &report, double &initial,
               double &reached, bool &corrected);
    /// Equilibrium of the neighbourhood of the largest forces of `g` (LocalEquilibrium), then
    /// `g` and the residuals in `report` of the whole pack; true when the neighbourhood converged.
    bool local_correction(SpherePack &pack, const ContactMemoryMap &memory, Eigen::VectorXd &g,
                          EquilibriumReport &report);
    /// Residuals of the last evaluation into `report`; true when converged.
    bool converged(const Eigen::VectorXd &g, unsigned int n, bool stress, EquilibriumReport &report) const;
    /// The Newton step -(H + mu I)^-1 g, mu grown tenfold from 0 until the factorisation is
    /// positive definite; throws ConvergenceError if no shift helps.
    void newton_direction(const SpherePack &pack, bool stress, double p_c, const Eigen::VectorXd &g,
                          Eigen::VectorXd &step, EquilibriumReport &report);
    /// Shortens `step` so that no sphere moves farther than the maximum displacement relative
    /// to the affine motion of the box, and L by as much per grain across the box.
    void limit_step(const SpherePack &pack, bool stress, Eigen::VectorXd &step) const;
    /// The limit of a chord step with local corrections: a sphere that would move farther than
    /// the maximum displacement (relative to the box's affine motion) is a free mode of the
    /// reference Hessian, not a prediction: it moves with the box and is left to the local
    /// correction, while the rest of the step is taken whole (and L capped as in limit_step).
    void hold_free_spheres(const SpherePack &pack, Eigen::VectorXd &step) const;
    /// Backtracking Armijo search along `step` from `pack`; false if the energy never decreased.
    bool line_search(SpherePack &pack, const ContactMemoryMap &memory, bool stress, double p_c,
                     const Eigen::VectorXd &g, const Eigen::VectorXd &step, double energy);
    void finish(const SpherePack &pack, bool stress, double p_c, EquilibriumReport &report);
    double handover_force(const SpherePack &pack, bool stress, double p_c) const;
    void ensure_solver(unsigned int n_dofs, bool periodic);
  };
}  // namespace pscreep::aggregate_dem
