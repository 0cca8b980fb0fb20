#include "distributed_equilibrium.h"

#include "../fire_dynamics.h"
#include "../../common/input_error.h"

#include <cmath>

namespace pscreep::aggregate_dem
{
  namespace
  {
    /// This rank's slab of the pack: the System of fire::Dynamics (fire_dynamics.h). The sums
    /// and maxima are over all ranks; every rank moves the box by the same amount.
    class DistributedFireSystem
    {
    public:
      DistributedFireSystem(DistributedEnergy &energy, const ContactLaw &law, bool stress, double p_c)
          : energy_(energy), pack_(energy.pack()), law_(law), stress_(stress), p_c_(p_c)
      {
      }
      unsigned int n() const { return pack_.n_owned(); }
      std::vector<Eigen::Vector3d> &positions() { return pack_.local().position; }
      const BoxAxes &box_axes() const { return energy_.box_axes(); }
      double box_coordinate() const { return pack_.local().box_coordinate(box_axes()); }
      void scale_box(double f) { pack_.local().set_box_coordinate(box_axes(), box_coordinate() * f); }
      double volume() const { return pack_.local().volume(); }
      void evaluate(Eigen::VectorXd &g)
      {
        energy_.update();
        energy_.evaluate(false);
        energy_.gradient(stress_, p_c_, g);
      }
      void sphere_stiffness(std::vector<double> &k) const { energy_.sphere_stiffness(k); }
      double sum(double first, const std::vector<double> &terms) const { return first + pack_.sum_over_spheres(terms); }
      double max(double local) const { return pack_.max(local); }
      double affine_stiffness() { return energy_.affine_stiffness(); }
      double first_contact_stiffness() const
      {
        const bool any = pack_.max(energy_.local().candidates().empty() ? 0. : 1.) > 0.;
        return any ? 1e-3 * law_.E_grain_grain * pack_.mean_radius() : 1.;
      }
      double n_total() const { return pack_.n_global(); }
      double r_mean() const { return pack_.mean_radius(); }
      double r_min() const { return pack_.min_radius(); }

    private:
      DistributedEnergy &energy_;
      DistributedPack &pack_;
      const ContactLaw &law_;
      const bool stress_;
      const double p_c_;
    };

    void to_trilinos(const DistributedPack &pack, const Eigen::VectorXd &v, dealii::TrilinosWrappers::MPI::Vector &t)
    {
      t.reinit(pack.owned_dofs(), pack.communicator());
      for (unsigned int r = 0; r < 3 * pack.n_owned(); ++r) t[3 * pack.first_owned() + r] = v[r];
      t.compress(dealii::VectorOperation::insert);
    }

    void from_trilinos(const DistributedPack &pack, const dealii::TrilinosWrappers::MPI::Vector &t, Eigen::VectorXd &v)
    {
      for (unsigned int r = 0; r < 3 * pack.n_owned(); ++r) v[r] = t[3 * pack.first_owned() + r];
    }
  }  // namespace

  DistributedEquilibrium::DistributedEquilibrium(MPI_Comm comm, const ContactLaw &law,
                                                 const EquilibriumParameters &settings)
      : comm_(comm), law_(law), settings_(settings),
        // Multigrid CG converges in tens of iterations on a positive definite Hessian; hundreds
        // mean it is (nearly) indefinite, which a shift settles faster than more iterations.
        krylov_(settings.linear_solver.relative_tolerance, std::min(settings.linear_solver.max_iterations, 500u)),
        gathered_(settings.linear_solver)
  {
  }

  std::string DistributedEquilibrium::linear_solver_description() const
  {
    if (settings_.distributed_solver == "multigrid") return "distributed CG + algebraic multigrid (Trilinos ML)";
    const std::string name = gathered_.solver_name();
    return "gathered on every rank: " + (name.empty() ? std::string("no Newton step") : name);
  }

  void DistributedEquilibrium::start_progress(const SpherePack &pack)
  {
    // Every rank has the same global residuals; the first prints them.
    const bool first = dealii::Utilities::MPI::this_mpi_process(comm_) == 0;
    progress_.emplace("equilibrium of " + std::to_string(pack.size()) + " spheres on " +
                        std::to_string(dealii::Utilities::MPI::n_mpi_processes(comm_)) + " ranks",
                      first ? settings_.progress_interval : 0.);
  }

  EquilibriumReport DistributedEquilibrium::solve_strain_controlled(SpherePack &pack, const ContactMemoryMap &memory)
  {
    return solve(pack, memory, false, 0., settings_.newton_budget);
  }

  EquilibriumReport DistributedEquilibrium::solve_stress_controlled(SpherePack &pack, const ContactMemoryMap &memory,
                                                                    double p_c)
  {
    require_positive("confining pressure of a stress-controlled equilibrium", p_c, "Pa");
    return solve(pack, memory, true, p_c, settings_.newton_budget);
  }

  EquilibriumReport DistributedEquilibrium::relax_strain_controlled(SpherePack &pack, const ContactMemoryMap &memory,
                                                                    double force_target, unsigned int max_iterations)
  {
    EquilibriumReport report;
    DistributedPack slab(comm_, pack, memory, settings_.skin * pack.mean_radius());
    DistributedEnergy energy(slab, law_, settings_.skin);
    DistributedFireSystem system(energy, law_, false, 0.);
    start_progress(pack);
    const FireReport fire = fire::relax(system, false, 0., force_target, max_iterations, settings_.fire(), &*progress_);
    report.relaxation_iterations = fire.iterations;
    report.max_unbalanced_force = fire.max_unbalanced_force;
    counters_.relaxation_iterations += fire.iterations;
    finish(slab, energy, pack, report);
    return report;
  }

  void DistributedEquilibrium::set_reference_state(const SpherePack &pack, const ContactMemoryMap &, double p_c)
  {
    require_positive("confining pressure of a creep stage", p_c, "Pa");
    reference_ = Reference{pack, p_c};
  }

  EquilibriumReport DistributedEquilibrium::solve_from_reference(SpherePack &pack, const ContactMemoryMap &memory,
                                                                 const Eigen::Vector3d &strain)
  {
    if (!reference_) throw std::logic_error("DistributedEquilibrium::solve_from_reference without a reference");
    pack = reference_->pack;
    if (strain != Eigen::Vector3d::Ones()) pack.strain_affinely(strain);
    const EquilibriumReport report =
      solve(pack, memory, true, reference_->p_c, std::max(1u, settings_.newton_budget_after_relaxation));
    ++(report.relaxation_iterations == 0 ? counters_.stages_by_newton : counters_.stages_relaxed);
    return report;
  }

  CreepEquilibrium::WorkCounters DistributedEquilibrium::work_counters() const
  {
    return {{"newton_iterations", counters_.newton_iterations},
            {"relaxation_iterations", counters_.relaxation_iterations},
            {"preconditioner_setups", counters_.preconditioners},
            {"krylov_iterations", counters_.krylov_iterations},
            {"stages_converged_by_newton", counters_.stages_by_newton},
            {"stages_relaxed_by_fire", counters_.stages_relaxed}};
  }

  void DistributedEquilibrium::restore_work_counters(const std::vector<unsigned long> &v)
  {
    if (v.size() != 6) throw std::logic_error("DistributedEquilibrium::restore_work_counters: 6 counters expected");
    counters_.newton_iterations = v[0];
    counters_.relaxation_iterations = v[1];
    counters_.preconditioners = v[2];
    counters_.krylov_iterations = v[3];
    counters_.stages_by_newton = v[4];
    counters_.stages_relaxed = v[5];
  }

  EquilibriumReport DistributedEquilibrium::solve(SpherePack &pack, const ContactMemoryMap &memory, bool stress,
                                                  double p_c, unsigned int newton_first)
  {
    EquilibriumReport report;
    report.stress_controlled = stress;
    report.target_pressure = p_c;
    reset_shift();
    DistributedPack slab(comm_, pack, memory, settings_.skin * pack.mean_radius());
    DistributedEnergy energy(slab, law_, settings_.skin);
    energy.set_box_axes(axes_);
    start_progress(pack);
    if (!settings_.relaxation) newton(energy, stress, p_c, report, 0);
    else if (newton_first == 0 || !newton_or_undo(energy, stress, p_c, report, newton_first))
      {
        reset_shift();
        relax_then_newton(energy, stress, p_c, report);
      }
    counters_.newton_iterations += report.iterations;
    counters_.relaxation_iterations += report.relaxation_iterations;
    counters_.preconditioners += report.factorizations;
    finish(slab, energy, pack, report);
    if (stress) report.pressure_error = std::abs(report.box_stress - p_c) / p_c;
    return report;
  }

  void DistributedEquilibrium::finish(DistributedPack &slab, DistributedEnergy &energy, SpherePack &pack,
                                      EquilibriumReport &report)
  {
    energy.update();
    energy.evaluate(false);
    report.pressure = energy.pressure();
    report.axis_stress = energy.axis_stress();
    report.box_stress = mean_stress_of_axes(axes_, report.pressure, report.axis_stress);
    report.box_side = slab.local().box_coordinate(axes_);
    report.box = slab.local().box;
    slab.gather(pack);
    counters_.communication += slab.communication();
  }

  double DistributedEquilibrium::handover_force(const DistributedEnergy &energy, bool stress, double p_c) const
  {
    const double p = stress ? p_c : energy.pressure();
    const double r = energy.pack().mean_radius();
    return std::max(settings_.force_tolerance, settings_.handover * p * r * r);
  }

  void DistributedEquilibrium::relax_then_newton(DistributedEnergy &energy, bool stress, double p_c,
                                                 EquilibriumReport &report)
  {
    // As QuasiStaticEquilibrium::relax_then_newton: FIRE to the handover force, a few Newton
    // iterations, and FIRE to a tenth of the force whenever Newton has not converged by then.
    const FireParameters fire_settings = settings_.fire();
    for (double target = handover_force(energy, stress, p_c);;
         target = std::max(settings_.force_tolerance, 0.1 * target))
      {
        DistributedFireSystem system(energy, law_, stress, p_c);
        const FireReport fire =
          fire::relax(system, stress, p_c, target, settings_.max_relaxation_iterations, fire_settings, &*progress_);
        report.relaxation_iterations += fire.iterations;
        if (target <= settings_.force_tolerance || fire.iterations >= settings_.max_relaxation_iterations)
          {
            newton(energy, stress, p_c, report, 0);
            return;
          }
        // A Newton attempt that does not converge within its budget is undone: FIRE resumes from
        // its own state (with the multigrid solver, Newton's round-off follows the partition).
        if (newton_or_undo(energy, stress, p_c, report, settings_.newton_budget_after_relaxation)) return;
        ++report.relaxation_restarts;
      }
  }

  void DistributedEquilibrium::set_box_axes(const BoxAxes &axes) { axes_ = axes; }

  bool DistributedEquilibrium::newton_or_undo(DistributedEnergy &energy, bool stress, double p_c,
                                              EquilibriumReport &report, unsigned int budget)
  {
    DistributedPack &pack = energy.pack();
    const std::vector<Eigen::Vector3d> start(pack.local().position.begin(),
                                             pack.local().position.begin() + pack.n_owned());
    const Eigen::Vector3d start_box = pack.local().box;
    if (newton(energy, stress, p_c, report, budget)) return true;
    std::copy(start.begin(), start.end(), pack.local().position.begin());
    pack.local().box = start_box;
    energy.update();
    return false;
  }

  bool DistributedEquilibrium::converged(const DistributedEnergy &energy, const Eigen::VectorXd &g, bool stress,
                                         EquilibriumReport &report) const
  {
    report.max_unbalanced_force = energy.max_sphere_force(g);
    report.box_force_residual = stress ? std::abs(g[g.size() - 1]) : 0.;
    return report.max_unbalanced_force <= settings_.force_tolerance &&
           report.box_force_residual <= settings_.force_tolerance;
  }

  bool DistributedEquilibrium::newton(DistributedEnergy &energy, bool stress, double p_c, EquilibriumReport &report,
                                      unsigned int budget)
  {
    Eigen::VectorXd g, step;
    for (unsigned int it = 0;; ++it)
      {
        energy.update();
        energy.evaluate(true);
        const double value = energy.energy(stress, p_c);
        energy.gradient(stress, p_c, g);
        const bool done = converged(energy, g, stress, report);
        progress_->iteration("Newton", it, report.max_unbalanced_force, report.box_force_residual,
                             settings_.force_tolerance);
        if (done) return true;
        if (budget > 0 && it >= budget) return false;
        if (it >= settings_.max_iterations)
          {
            throw ConvergenceError(
              report.not_converged_message("distributed equilibrium", it, settings_.force_tolerance));
          }
        ++report.iterations;
        const double slope = newton_direction(energy, stress, p_c, g, step, report);
        const double scale = limit_step(energy.pack(), stress, step);
        if (!line_search(energy, stress, p_c, step, scale * slope, value))
          {
            if (budget > 0) return false;
            throw ConvergenceError("distributed equilibrium: line search failed (no decrease of the energy "
                                   "along the Newton direction); use smaller load increments");
          }
      }
  }

  void DistributedEquilibrium::reset_shift()
  {
    last_shift_ = 0.;
    gathered_.reset_shift();
  }

  double DistributedEquilibrium::newton_direction(DistributedEnergy &energy, bool stress, double p_c,
                                                  const Eigen::VectorXd &g, Eigen::VectorXd &step,
                                                  EquilibriumReport &report)
  {
    return settings_.distributed_solver == "multigrid" ? multigrid_direction(energy, stress, p_c, g, step, report)
                                                       : gathered_direction(energy, stress, p_c, g, step, report);
  }

  double DistributedEquilibrium::gathered_direction(DistributedEnergy &energy, bool stress, double p_c,
                                                    const Eigen::VectorXd &g, Eigen::VectorXd &step,
                                                    EquilibriumReport &report)
  {
    const DistributedPack &pack = energy.pack();
    std::vector<DistributedEnergy::HessianEntry> entries;
    energy.hessian_entries(stress, p_c, true, entries);
    gathered_.assemble(energy, entries, stress);
    Eigen::VectorXd g_whole, step_whole;
    gathered_.gather(pack, g, stress, g_whole);
    unsigned int linear_iterations = 0;
    const double mu =
      gathered_.solve(g_whole, energy.stiffness_scale(), step_whole, report.factorizations, linear_iterations);
    counters_.krylov_iterations += linear_iterations;
    if (mu > 0.) ++report.shifted_steps;
    step.resize(g.size());
    step.head(3 * pack.n_owned()) = step_whole.segment(3 * pack.first_owned(), 3 * pack.n_owned());
    if (stress) step[step.size() - 1] = step_whole[step_whole.size() - 1];
    return g_whole.dot(step_whole);
  }

  double DistributedEquilibrium::multigrid_direction(DistributedEnergy &energy, bool stress, double p_c,
                                                     const Eigen::VectorXd &g, Eigen::VectorXd &step,
                                                     EquilibriumReport &report)
  {
    // As the serial path: unshifted first unless the last iteration needed a shift, then a
    // tenfold growing shift until the solve meets no negative curvature.
    double mu = last_shift_;
    for (;;)
      {
        ++report.factorizations;
        if (shifted_step(energy, stress, p_c, mu, g, step)) break;
        mu = next_shift(mu, energy.stiffness_scale());
        if (mu > 1e3 * energy.stiffness_scale())
          throw ConvergenceError("distributed equilibrium: no shift of the Hessian gave a descent direction; "
                                 "the pack may have lost all contacts (check the pressures), or raise "
                                 "'Equilibrium/Maximum iterations' of the linear solver");
      }
    last_shift_ = mu > 1e-7 * energy.stiffness_scale() ? 0.1 * mu : 0.;
    if (mu > 0.) ++report.shifted_steps;
    const DistributedPack &pack = energy.pack();
    return pack.sum(g.head(3 * pack.n_owned()).dot(step.head(3 * pack.n_owned()))) +
           (stress ? g[g.size() - 1] * step[step.size() - 1] : 0.);
  }

  bool DistributedEquilibrium::shifted_step(DistributedEnergy &energy, bool stress, double p_c, double mu,
                                            const Eigen::VectorXd &g, Eigen::VectorXd &step)
  {
    const DistributedPack &pack = energy.pack();
    dealii::TrilinosWrappers::SparseMatrix H;
    dealii::TrilinosWrappers::MPI::Vector box_column, rhs, a, b;
    double box_diagonal = 0.;
    energy.hessian(stress, p_c, true, mu, H, box_column, box_diagonal);
    krylov_.initialize(H);
    // H_xx a = -g_x, and under stress control H_xx b = -h_xL: dx = a + b dL with
    // dL = -(g_L + h_xL . a) / (h_LL + h_xL . b), the Schur complement of L.
    to_trilinos(pack, -g, rhs);
    a.reinit(rhs);
    bool ok = krylov_.solve(rhs, a);
    counters_.krylov_iterations += krylov_.last_iterations();
    step.resize(g.size());
    from_trilinos(pack, a, step);
    if (ok && stress)
      {
        rhs = box_column;
        rhs *= -1.;
        b.reinit(rhs);
        ok = krylov_.solve(rhs, b);
        counters_.krylov_iterations += krylov_.last_iterations();
        const double schur = box_diagonal + (box_column * b);
        if (!(schur > 0.)) return false;
        const double dL = -(g[g.size() - 1] + (box_column * a)) / schur;
        a.add(dL, b);
        from_trilinos(pack, a, step);
        step[step.size() - 1] = dL;
      }
    if (!ok) return false;
    return pack.sum(g.head(3 * pack.n_owned()).dot(step.head(3 * pack.n_owned()))) +
             (stress ? g[g.size() - 1] * step[step.size() - 1] : 0.) <
           0.;
  }

  double DistributedEquilibrium::limit_step(const DistributedPack &pack, bool stress, Eigen::VectorXd &step) const
  {
    const unsigned int n = pack.n_owned();
    const SpherePack &local = pack.local();
    const double max_move = settings_.max_displacement * pack.min_radius();
    const double dL = stress ? step[3 * n] : 0., L = local.box_coordinate(axes_);
    const Eigen::Vector3d affine = axes_ * (dL / L);  // the box's affine strain per axis
    double largest = 0.;
    for (unsigned int i = 0; i < n; ++i)
      largest = std::max(largest, (step.segment<3>(3 * i) - local.position[i].cwiseProduct(affine)).norm());
    largest = pack.max(largest);
    double scale = largest > max_move ? max_move / largest : 1.;
    const double box_cap = max_move * std::max(1., L / (2. * pack.mean_radius()));
    if (std::abs(dL) > box_cap) scale = std::min(scale, box_cap / std::abs(dL));
    step *= scale;
    return scale;
  }

  bool DistributedEquilibrium::line_search(DistributedEnergy &energy, bool stress, double p_c,
                                           const Eigen::VectorXd &step, double slope, double energy_value)
  {
    DistributedPack &pack = energy.pack();
    const unsigned int n = pack.n_owned();
    SpherePack &local = pack.local();
    const std::vector<Eigen::Vector3d> start(local.position.begin(), local.position.begin() + n);
    const double start_box = local.box_coordinate(axes_);
    // Near the solution the decrease drops below round-off: the Newton step is then taken.
    const double roundoff = 1e-13 * std::abs(energy_value) + 1e-300;
    double alpha = 1.;
    for (int ls = 0; ls < 40; ++ls, alpha *= 0.5)
      {
        for (unsigned int i = 0; i < n; ++i) local.position[i] = start[i] + alpha * step.segment<3>(3 * i);
        if (stress) local.set_box_coordinate(axes_, start_box + alpha * step[3 * n]);
        energy.update();
        energy.evaluate(true);
        const double trial = energy.energy(stress, p_c);
        if (trial <= energy_value + 1e-4 * alpha * slope || std::abs(alpha * slope) < roundoff) return true;
      }
    for (unsigned int i = 0; i < n; ++i) local.position[i] = start[i];
    local.set_box_coordinate(axes_, start_box);
    energy.update();
    return false;
  }
}  // namespace pscreep::aggregate_dem
