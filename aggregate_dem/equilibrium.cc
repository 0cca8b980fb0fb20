#include "equilibrium.h"

#include "parallel.h"

#include "../common/input_error.h"
#include "../common/parameters.h"

#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pscreep::aggregate_dem
{
  void EquilibriumParameters::add_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;
    using dealii::Patterns::Selection;
    prm.enter_subsection("Equilibrium");
    add_parameter(prm, "Force tolerance", force_tolerance, "N",
                  "Converged when the unbalanced force on every sphere (and, under stress control, "
                  "on the box) is below this.",
                  Double(0.));
    add_parameter(prm, "Maximum iterations", max_iterations, "-", "Newton iterations per solve.", Integer(1, 100000));
    add_parameter(prm, "Neighbour skin", skin, "mean radii",
                  "Verlet skin of the neighbour list; the list is rebuilt when a sphere moved half of it.", Double(0.));
    add_parameter(prm, "Maximum displacement per iteration", max_displacement, "min radii",
                  "A Newton step is shortened so that no sphere (and no wall) moves farther.", Double(0.));
    add_parameter(prm, "Relaxation", relaxation, "-",
                  "Relax far-from-equilibrium states (jamming, first loading) with FIRE before Newton.");
    add_parameter(prm, "Newton iterations before relaxation", newton_budget, "-",
                  "With Relaxation, Newton tries this many iterations first; if it has not converged, "
                  "FIRE relaxes the pack and Newton finishes (0: FIRE first, the default: Newton "
                  "iterations cost 100 FIRE iterations at 500 spheres and most load steps rearrange).",
                  Integer(0, 1000));
    add_parameter(prm, "Relaxation handover", handover, "p r_mean^2",
                  "FIRE hands over to Newton when the unbalanced force is below this times p r_mean^2 "
                  "(p: the confining pressure, or the wall pressure under strain control).",
                  Double(0.));
    add_parameter(prm, "Newton iterations after relaxation", newton_budget_after_relaxation, "-",
                  "Newton iterations after FIRE handed over; if Newton has not converged by then, FIRE "
                  "relaxes again to a tenth of the handover force.",
                  Integer(1, 1000));
    add_parameter(prm, "Relaxation time step", relaxation_time_step, "1/sqrt(k/m)",
                  "Largest FIRE time step, in units of the stiffest sphere's period / 2 pi (masses are the "
                  "spheres' contact stiffnesses, so 1.4 is the stability limit of the stiffest mode).",
                  Double(0.01, 1.4));
    add_parameter(prm, "Maximum relaxation iterations", max_relaxation_iterations, "-",
                  "FIRE iterations per solve before Newton takes over anyway.", Integer(0, 100000000));
    add_parameter(prm, "Chord steps", chord_steps, "-",
                  "Creep stages: steps with the factorised Hessian of the last accepted state before "
                  "Newton refactorises.",
                  Integer(0, 100));
    add_parameter(prm, "Local corrections", local_corrections, "-",
                  "Creep stages: when the chord steps stall, Newton on the neighbourhood of the largest "
                  "unbalanced forces alone (the rest of the pack and the box held), then chord steps again; "
                  "at most this many times per stage before Newton on the whole pack (0: none).",
                  Integer(0, 100));
    add_parameter(prm, "Stage Newton iterations", stage_newton_budget, "-",
                  "Creep stages: Newton iterations on the whole pack after the chord steps and local corrections "
                  "stalled; if Newton has not converged by then, FIRE relaxes the stage and Newton finishes "
                  "(as in a stress-controlled solve).",
                  Integer(1, 100000));
    add_parameter(prm, "Local correction layers", local_layers, "-",
                  "Neighbour layers (in the neighbour list) around the largest forces that a local correction moves.",
                  Integer(0, 100));
    add_parameter(prm, "Linear solver", linear_solver.method, "-",
                  "Newton's linear solve: supernodal Cholesky (cholmod), simplicial LDL^T (ldlt), "
                  "incomplete-Cholesky CG (pcg), or auto (ldlt below 3000 unknowns, pcg above 'Iterative solver "
                  "threshold', cholmod between; a periodic cell: cholmod up to the threshold).",
                  Selection("auto|cholmod|ldlt|pcg"));
    add_parameter(prm, "Iterative solver threshold", linear_solver.iterative_threshold, "unknowns",
                  "'Linear solver = auto' takes pcg above this many unknowns (3 per sphere).", Integer(1));
    add_parameter(prm, "Distributed linear solver", distributed_solver, "-",
                  "Newton's linear solve under mpirun with several ranks: gathered (the whole system on every rank, "
                  "solved by 'Linear solver': the same result for any number of ranks) or multigrid (distributed "
                  "CG with algebraic multigrid: less memory per rank for the largest packs, round-off that depends "
                  "on the number of ranks).",
                  Selection("gathered|multigrid"));
    add_parameter(prm, "Threads", threads, "-",
                  "Threads for contact detection, evaluation and relaxation (0: all cores; one per rank "
                  "under mpirun with several ranks). "
                  "Results are bitwise the same for any number.",
                  Integer(0, 1024));
    add_parameter(prm, "Progress interval", progress_interval, "s",
                  "Wall time between progress lines (FIRE or Newton iteration, largest unbalanced force, box "
                  "residual) from inside one solve; a shorter solve prints none. 0: none.",
                  Double(0.));
    prm.leave_subsection();
  }

  void EquilibriumParameters::validate() const
  {
    require_positive("Equilibrium/Force tolerance", force_tolerance, "N");
    require_positive("Equilibrium/Neighbour skin", skin, "mean radii");
    require_positive("Equilibrium/Maximum displacement per iteration", max_displacement, "min radii");
    if (distributed_solver != "gathered" && distributed_solver != "multigrid")
      throw InputError("Equilibrium/Distributed linear solver is '" + distributed_solver +
                       "'; it must be gathered or multigrid");
  }

  std::string EquilibriumReport::describe() const
  {
    std::ostringstream s;
    s.precision(4);
    s << (stress_controlled ? "stress control" : "strain control") << ": " << iterations << " iterations ("
      << relaxation_iterations << " FIRE, " << factorizations << " factorisations";
    if (local_factorizations > 0) s << ", " << local_factorizations << " of local corrections";
    s << "), max unbalanced force " << max_unbalanced_force << " N";
    if (relaxation_restarts > 0) s << ", " << relaxation_restarts << " FIRE restarts after Newton";
    if (stress_controlled)
      s << ", box force residual " << box_force_residual << " N, p = " << pressure << " Pa (target " << target_pressure
        << " Pa, relative error " << pressure_error << ")";
    else s << ", p = " << pressure << " Pa";
    if (box[0] == box[1] && box[1] == box[2]) s << ", L = " << box_side << " m";
    else
      s << ", L = (" << box[0] << ", " << box[1] << ", " << box[2] << ") m, p per axis (" << axis_stress[0] << ", "
        << axis_stress[1] << ", " << axis_stress[2] << ") Pa";
    return s.str();
  }

  std::string EquilibriumReport::not_converged_message(const std::string &solver, unsigned int n,
                                                       double tolerance) const
  {
    std::ostringstream m;
    m << solver << " (" << (stress_controlled ? "stress" : "strain") << " control) not reached in " << n
      << " Newton iterations: max unbalanced force " << max_unbalanced_force << " N, box force residual "
      << box_force_residual << " N > tolerance " << tolerance
      << " N; raise 'Equilibrium/Maximum iterations', loosen 'Equilibrium/Force tolerance' "
         "or use smaller load increments";
    return m.str();
  }

  struct QuasiStaticEquilibrium::Reference
  {
    explicit Reference(const ContactLaw &law, double skin) : energy(law, skin) {}
    SpherePack pack;                             // the accepted state every stage starts from
    PackEnergy energy;                           // its neighbour list
    std::unique_ptr<NewtonLinearSolver> solver;  // its factorised Hessian
    unsigned long analyzed_pattern = ~0ul;       // energy.pattern_version() of the solver's symbolic analysis
    double p_c = 0.;
    bool valid = false;  // the factorisation succeeded
  };

  QuasiStaticEquilibrium::QuasiStaticEquilibrium(const ContactLaw &law, const EquilibriumParameters &s)
      : law_(law), settings_(s), energy_(law, s.skin)
  {
  }

  QuasiStaticEquilibrium::~QuasiStaticEquilibrium() = default;

  void QuasiStaticEquilibrium::start_progress(const SpherePack &pack)
  {
    progress_.emplace("equilibrium of " + std::to_string(pack.size()) + " spheres", settings_.progress_interval);
  }

  std::string QuasiStaticEquilibrium::linear_solver_name(unsigned int n_dofs, bool periodic) const
  {
    return create_linear_solver(settings_.linear_solver, n_dofs, periodic)->name();
  }

  void QuasiStaticEquilibrium::set_box_axes(const BoxAxes &axes)
  {
    energy_.set_box_axes(axes);
    if (reference_) reference_->energy.set_box_axes(axes);
  }

  EquilibriumReport QuasiStaticEquilibrium::solve_strain_controlled(SpherePack &pack, const ContactMemoryMap &memory)
  {
    return solve(pack, memory, false, 0.);
  }

  EquilibriumReport QuasiStaticEquilibrium::solve_stress_controlled(SpherePack &pack, const ContactMemoryMap &memory,
                                                                    double p_c)
  {
    require_positive("confining pressure of a stress-controlled equilibrium", p_c, "Pa");
    return solve(pack, memory, true, p_c);
  }

  EquilibriumReport QuasiStaticEquilibrium::relax_strain_controlled(SpherePack &pack, const ContactMemoryMap &memory,
                                                                    double force_target, unsigned int max_iterations)
  {
    energy_.rebuild(pack, memory);
    start_progress(pack);
    const FireReport fire =
      fire_relax(energy_, pack, memory, false, 0., force_target, max_iterations, settings_.fire(), &*progress_);
    EquilibriumReport report;
    report.relaxation_iterations = fire.iterations;
    report.max_unbalanced_force = fire.max_unbalanced_force;
    finish(pack, false, 0., report);
    return report;
  }

  EquilibriumReport QuasiStaticEquilibrium::solve(SpherePack &pack, const ContactMemoryMap &memory, bool stress,
                                                  double p_c)
  {
    EquilibriumReport report;
    report.stress_controlled = stress;
    report.target_pressure = p_c;
    last_shift_ = 0.;
    // A fresh neighbour list: every solve depends only on its inputs (bitwise restarts).
    energy_.rebuild(pack, memory);
    start_progress(pack);
    // Optionally Newton first (near equilibrium it needs a few iterations); otherwise, or if it
    // has not converged within its budget, FIRE, then Newton.
    const bool done = settings_.relaxation && settings_.newton_budget > 0 &&
                      newton(pack, memory, stress, p_c, report, settings_.newton_budget);
    if (!done)
      {
        if (settings_.relaxation) relax_then_newton(pack, memory, stress, p_c, report);
        else newton(pack, memory, stress, p_c, report);
      }
    finish(pack, stress, p_c, report);
    return report;
  }

  double QuasiStaticEquilibrium::handover_force(const SpherePack &pack, bool stress, double p_c) const
  {
    double p = p_c;
    if (!stress) p = energy_.pressure(pack);
    const double r = pack.mean_radius();
    return std::max(settings_.force_tolerance, settings_.handover * p * r * r);
  }

  FireParameters EquilibriumParameters::fire() const
  {
    FireParameters s;
    s.dt_max = relaxation_time_step;
    s.dt_start = std::min(s.dt_start, s.dt_max);
    return s;
  }

  void QuasiStaticEquilibrium::relax_then_newton(SpherePack &pack, const ContactMemoryMap &memory, bool stress,
                                                 double p_c, EquilibriumReport &report)
  {
    // FIRE to the handover force, then a few Newton iterations. If Newton has not converged by
    // then, the pack was still rearranging: relax further (to a tenth of the force) and retry,
    // until FIRE reaches the tolerance itself and Newton finishes without a budget.
    for (double target = handover_force(pack, stress, p_c);; target = std::max(settings_.force_tolerance, 0.1 * target))
      {
        energy_.evaluate(pack, false);
        const FireReport fire = fire_relax(energy_, pack, memory, stress, p_c, target,
                                           settings_.max_relaxation_iterations, settings_.fire(), &*progress_);
        report.relaxation_iterations += fire.iterations;
        if (target <= settings_.force_tolerance || fire.iterations >= settings_.max_relaxation_iterations)
          {
            newton(pack, memory, stress, p_c, report);
            return;
          }
        if (newton(pack, memory, stress, p_c, report, settings_.newton_budget_after_relaxation)) return;
        ++report.relaxation_restarts;
      }
  }

  bool QuasiStaticEquilibrium::converged(const Eigen::VectorXd &g, unsigned int n, bool stress,
                                         EquilibriumReport &report) const
  {
    double sphere = 0.;
    for (unsigned int i = 0; i < n; ++i) sphere = std::max(sphere, g.segment<3>(3 * i).norm());
    report.max_unbalanced_force = sphere;
    report.box_force_residual = stress ? std::abs(g[3 * n]) : 0.;
    return sphere <= settings_.force_tolerance && report.box_force_residual <= settings_.force_tolerance;
  }

  bool QuasiStaticEquilibrium::newton(SpherePack &pack, const ContactMemoryMap &memory, bool stress, double p_c,
                                      EquilibriumReport &report, unsigned int budget)
  {
    const unsigned int n = pack.size();
    Eigen::VectorXd g, step;
    for (unsigned int it = 0;; ++it)
      {
        energy_.evaluate(pack, true);
        const double energy = energy_.energy(pack, stress, p_c);
        energy_.gradient(pack, stress, p_c, g);
        const bool done = converged(g, n, stress, report);
        progress_->iteration("Newton", it, report.max_unbalanced_force, report.box_force_residual,
                             settings_.force_tolerance);
        if (done) return true;
        if (budget > 0 && it >= budget) return false;
        if (it >= settings_.max_iterations)
          {
            total_iterations_ += report.iterations;
            report.stress_controlled = stress;
            throw ConvergenceError(report.not_converged_message("equilibrium", it, settings_.force_tolerance));
          }
        ++report.iterations;
        newton_direction(pack, stress, p_c, g, step, report);
        limit_step(pack, stress, step);
        if (!line_search(pack, memory, stress, p_c, g, step, energy))
          {
            if (budget > 0) return false;
            total_iterations_ += report.iterations;
            throw ConvergenceError("equilibrium: line search failed (no decrease of the energy along "
                                   "the Newton direction); use smaller load increments");
          }
      }
  }

  void QuasiStaticEquilibrium::ensure_solver(unsigned int n_dofs, bool periodic)
  {
    if (!solver_ || solver_->name() != linear_solver_name(n_dofs, periodic))
      {
        solver_ = create_linear_solver(settings_.linear_solver, n_dofs, periodic);
        factorized_pattern_ = ~0ul;
      }
  }

  void QuasiStaticEquilibrium::newton_direction(const SpherePack &pack, bool stress, double p_c,
                                                const Eigen::VectorXd &g, Eigen::VectorXd &step,
                                                EquilibriumReport &report)
  {
    const Eigen::SparseMatrix<double> &H = energy_.hessian(pack, stress, p_c, true);
    ensure_solver(H.rows(), pack.periodic());
    const unsigned long pattern = energy_.pattern_version() * 2 + (stress ? 1 : 0);
    const bool new_pattern = pattern != factorized_pattern_;
    factorized_pattern_ = pattern;
    unsigned int linear_iterations = 0;
    const double mu = shifted_newton_step(*solver_, H, energy_.stiffness_scale(), new_pattern, last_shift_, g, step,
                                          report.factorizations, linear_iterations);
    if (mu > 0.) ++report.shifted_steps;
  }

  void QuasiStaticEquilibrium::limit_step(const SpherePack &pack, bool stress, Eigen::VectorXd &step) const
  {
    const unsigned int n = pack.size();
    const double max_move = settings_.max_displacement * pack.min_radius();
    const double dL = stress ? step[3 * n] : 0., L = pack.box_coordinate(energy_.box_axes());
    const Eigen::Vector3d affine = energy_.box_axes() * (dL / L);  // the box's affine strain per axis
    double largest = 0.;
    for (unsigned int i = 0; i < n; ++i)
      largest = std::max(largest, (step.segment<3>(3 * i) - pack.position[i].cwiseProduct(affine)).norm());
    double scale = largest > max_move ? max_move / largest : 1.;
    const double box_cap = max_move * std::max(1., L / (2. * pack.mean_radius()));
    if (std::abs(dL) > box_cap) scale = std::min(scale, box_cap / std::abs(dL));
    step *= scale;
  }

  void QuasiStaticEquilibrium::hold_free_spheres(const SpherePack &pack, Eigen::VectorXd &step) const
  {
    const unsigned int n = pack.size();
    const double max_move = settings_.max_displacement * pack.min_radius();
    const double L = pack.box_coordinate(energy_.box_axes());
    const double box_cap = max_move * std::max(1., L / (2. * pack.mean_radius()));
    double &dL = step[3 * n];
    if (std::abs(dL) > box_cap) dL = std::copysign(box_cap, dL);
    const Eigen::Vector3d strain = energy_.box_axes() * (dL / L);
    for (unsigned int i = 0; i < n; ++i)
      {
        const Eigen::Vector3d affine = pack.position[i].cwiseProduct(strain);
        if ((step.segment<3>(3 * i) - affine).norm() > max_move) step.segment<3>(3 * i) = affine;
      }
  }

  bool QuasiStaticEquilibrium::line_search(SpherePack &pack, const ContactMemoryMap &memory, bool stress, double p_c,
                                           const Eigen::VectorXd &g, const Eigen::VectorXd &step, double energy)
  {
    const unsigned int n = pack.size();
    const SpherePack start = pack;
    const double slope = g.dot(step);
    // Near the solution the decrease drops below round-off: the Newton step is then taken.
    const double roundoff = 1e-13 * std::abs(energy) + 1e-300;
    double alpha = 1.;
    for (int ls = 0; ls < 40; ++ls, alpha *= 0.5)
      {
        for (unsigned int i = 0; i < n; ++i) pack.position[i] = start.position[i] + alpha * step.segment<3>(3 * i);
        if (stress)
          pack.set_box_coordinate(energy_.box_axes(), start.box_coordinate(energy_.box_axes()) + alpha * step[3 * n]);
        energy_.update(pack, memory);
        energy_.evaluate(pack, true);
        const double trial = energy_.energy(pack, stress, p_c);
        if (trial <= energy + 1e-4 * alpha * slope || std::abs(alpha * slope) < roundoff) return true;
      }
    pack = start;
    return false;
  }

  void QuasiStaticEquilibrium::finish(const SpherePack &pack, bool stress, double p_c, EquilibriumReport &report)
  {
    total_iterations_ += report.iterations;
    counters_.factorizations += report.factorizations;
    report.pressure = energy_.pressure(pack);
    report.box_side = pack.box_coordinate(energy_.box_axes());
    report.box = pack.box;
    report.axis_stress = energy_.axis_stress(pack);
    report.box_stress = mean_stress_of_axes(energy_.box_axes(), report.pressure, report.axis_stress);
    if (stress) report.pressure_error = std::abs(report.box_stress - p_c) / p_c;
  }

  void QuasiStaticEquilibrium::set_reference_state(const SpherePack &pack, const ContactMemoryMap &memory, double p_c)
  {
    if (!reference_) reference_ = std::make_unique<Reference>(law_, settings_.skin);
    Reference &ref = *reference_;
    ref.pack = pack;
    ref.p_c = p_c;
    ref.valid = false;
    ref.energy.set_box_axes(energy_.box_axes());
    if (settings_.chord_steps == 0) return;
    ref.energy.rebuild(pack, memory);
    ref.energy.evaluate(pack, false);
    // Contacts about to touch (within 1e-2 r_mean) enter the reference Hessian with their
    // first-touch stiffness: a rattler resting on a wall or a neighbour would otherwise be a
    // free mode of H0, and the first small force on it would give it a huge chord step. The
    // gap is what neighbours approach in a creep step at 1e4 spheres (0.1 % strain, ~150 new
    // contacts a step); E* a0 is ~2 % of a loaded contact's stiffness, so the extra springs of
    // pairs that do not close slow the chord steps little (docs/performance.md, 1e4 creep).
    const Eigen::SparseMatrix<double> &H = ref.energy.hessian(pack, true, p_c, true, 1e-2 * pack.mean_radius());
    // The symbolic analysis (ordering, elimination tree, supernodes) depends only on the
    // pattern, so it is kept while the reference's neighbour list has the same pairs: the
    // factorisation is then bitwise the one a fresh solver gives (restarts stay bitwise).
    const bool new_pattern = !ref.solver || ref.analyzed_pattern != ref.energy.pattern_version() ||
                             ref.solver->name() != linear_solver_name(H.rows(), pack.periodic());
    if (new_pattern) ref.solver = create_linear_solver(settings_.linear_solver, H.rows(), pack.periodic());
    ref.analyzed_pattern = ref.energy.pattern_version();
    unsigned int factorizations = 0;
    try
      {
        factorize_shifted(*ref.solver, H, ref.energy.stiffness_scale(), new_pattern, 0., factorizations);
        ref.valid = true;
      }
    catch (const ConvergenceError &)
      {
        // No predictor from this state: the stages fall back to Newton.
      }
    counters_.factorizations += factorizations;
  }

  bool QuasiStaticEquilibrium::chord(SpherePack &pack, const ContactMemoryMap &memory, EquilibriumReport &report,
                                     double &initial, double &reached, bool &corrected)
  {
    const unsigned int n = pack.size();
    Eigen::VectorXd g, step;
    energy_.evaluate(pack, false);
    energy_.gradient(pack, true, reference_->p_c, g);
    if (converged(g, n, true, report)) return true;
    double residual = std::max(report.max_unbalanced_force, report.box_force_residual);
    initial = reached = residual;
    unsigned int corrections = 0;
    for (unsigned int k = 0; settings_.chord_steps > 0;)
      {
        if (!reference_->solver->solve(-g, step)) return false;
        ++report.iterations;
        if (settings_.local_corrections > 0) hold_free_spheres(pack, step);
        else limit_step(pack, true, step);
        for (unsigned int i = 0; i < n; ++i) pack.position[i] += step.segment<3>(3 * i);
        pack.set_box_coordinate(energy_.box_axes(), pack.box_coordinate(energy_.box_axes()) + step[3 * n]);
        energy_.update(pack, memory);
        energy_.evaluate(pack, false);
        energy_.gradient(pack, true, reference_->p_c, g);
        if (converged(g, n, true, report)) return true;
        double next = std::max(report.max_unbalanced_force, report.box_force_residual);
        reached = next;
        if (next < 0.25 * residual && ++k < settings_.chord_steps)
          {
            residual = next;
            continue;
          }
        // Stalled (or the chord steps spent): the residual sits where the contacts changed.
        // Equilibrium there alone, then a fresh round of chord steps; Newton takes over when
        // the rounds are spent or the residual has grown beyond the stage's first.
        if (corrections >= settings_.local_corrections || !(next < initial)) return false;
        ++corrections;
        corrected = true;
        if (report.max_unbalanced_force > settings_.force_tolerance)
          {
            local_correction(pack, memory, g, report);
            next = std::max(report.max_unbalanced_force, report.box_force_residual);
            reached = next;
            if (report.max_unbalanced_force <= settings_.force_tolerance &&
                report.box_force_residual <= settings_.force_tolerance)
              return true;
          }
        residual = next;
        k = 0;
      }
    return false;
  }

  bool QuasiStaticEquilibrium::local_correction(SpherePack &pack, const ContactMemoryMap &memory, Eigen::VectorXd &g,
                                                EquilibriumReport &report)
  {
    if (!local_)
      {
        LocalEquilibrium::Parameters s;
        s.layers = settings_.local_layers;
        local_ = std::make_unique<LocalEquilibrium>(s);
      }
    const LocalEquilibrium::Result r = local_->solve(energy_, pack, memory, g, settings_.force_tolerance,
                                                     settings_.max_displacement * pack.min_radius());
    ++counters_.local_corrections;
    report.iterations += r.iterations;
    report.local_factorizations += r.factorizations;
    energy_.gradient(pack, true, reference_->p_c, g);  // the evaluations are the corrected pack's
    converged(g, pack.size(), true, report);
    return r.converged;
  }

  EquilibriumReport CreepEquilibrium::solve_from_reference(SpherePack &pack, const ContactMemoryMap &memory)
  {
    return solve_from_reference(pack, memory, Eigen::Vector3d::Ones());
  }

  EquilibriumReport QuasiStaticEquilibrium::solve_from_reference(SpherePack &pack, const ContactMemoryMap &memory,
                                                                 const Eigen::Vector3d &strain)
  {
    if (!reference_) throw std::logic_error("QuasiStaticEquilibrium::solve_from_reference without a reference");
    const double p_c = reference_->p_c;
    const bool strained = strain != Eigen::Vector3d::Ones();
    auto start = [&]() {
      pack = reference_->pack;
      if (strained) pack.strain_affinely(strain);
    };
    start();
    if (!reference_->valid) return solve(pack, memory, true, p_c);
    EquilibriumReport report;
    report.stress_controlled = true;
    report.target_pressure = p_c;
    start_progress(pack);
    // The reference's list at the reference's positions: as a rebuild, without the search
    // (a strained start rebuilds it if the strain moved a sphere by half the skin).
    energy_.adopt_list(reference_->energy, memory, pack);
    if (strained) energy_.update(pack, memory);
    double initial = 0., reached = 0.;
    bool corrected = false;
    if (chord(pack, memory, report, initial, reached, corrected))
      ++(corrected ? counters_.local_solves : counters_.chord_solves);
    else
      {
        ++counters_.newton_fallbacks;
        // The chord steps stalled: Newton from their last iterate, or from the reference
        // state if they made things worse.
        if (!(reached < initial))
          {
            start();
            energy_.adopt_list(reference_->energy, memory, pack);
            if (strained) energy_.update(pack, memory);
          }
        if (!settings_.relaxation) newton(pack, memory, true, p_c, report);
        else if (!newton(pack, memory, true, p_c, report, settings_.stage_newton_budget))
          relax_then_newton(pack, memory, true, p_c, report);
      }
    finish(pack, true, p_c, report);
    return report;
  }

  const std::vector<std::string> &QuasiStaticEquilibrium::work_counter_names()
  {
    static const std::vector<std::string> names{"factorizations", "stages_converged_by_chord_steps",
                                                "stages_finished_by_newton", "stages_converged_with_local_corrections",
                                                "local_corrections"};
    return names;
  }

  CreepEquilibrium::WorkCounters QuasiStaticEquilibrium::work_counters() const
  {
    const auto &n = work_counter_names();
    return {{n[0], counters_.factorizations},
            {n[1], counters_.chord_solves},
            {n[2], counters_.newton_fallbacks},
            {n[3], counters_.local_solves},
            {n[4], counters_.local_corrections}};
  }

  void QuasiStaticEquilibrium::restore_work_counters(const std::vector<unsigned long> &v)
  {
    if (v.size() != 5) throw std::logic_error("QuasiStaticEquilibrium::restore_work_counters: 5 counters expected");
    counters_ = {v[0], v[1], v[2], v[3], v[4]};
  }
}  // namespace pscreep::aggregate_dem
