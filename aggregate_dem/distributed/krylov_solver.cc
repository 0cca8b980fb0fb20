#include "krylov_solver.h"

#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>

namespace pscreep::aggregate_dem
{
  void AmgConjugateGradient::initialize(const dealii::TrilinosWrappers::SparseMatrix &H)
  {
    matrix_ = &H;
    const unsigned int n_local = H.local_size();
    std::vector<std::vector<bool>> translations(3, std::vector<bool>(n_local, false));
    for (unsigned int r = 0; r < n_local; ++r) translations[r % 3][r] = true;
    dealii::TrilinosWrappers::PreconditionAMG::AdditionalData data;
    data.elliptic = true;
    data.constant_modes = translations;
    data.smoother_sweeps = 2;
    data.aggregation_threshold = 1e-4;
    amg_.initialize(H, data);
  }

  namespace
  {
    struct NegativeCurvature
    {
    };
  }  // namespace

  bool AmgConjugateGradient::solve(const dealii::TrilinosWrappers::MPI::Vector &b,
                                   dealii::TrilinosWrappers::MPI::Vector &x)
  {
    dealii::SolverControl control(max_iterations_, relative_tolerance_ * b.l2_norm(), false, false);
    dealii::SolverCG<dealii::TrilinosWrappers::MPI::Vector> cg(control);
    // alpha = r.z / p.Ap: not positive means p.Ap <= 0 (the preconditioner is positive
    // definite). Stop at once: an indefinite matrix is the caller's to shift, and CG would
    // otherwise run to its iteration limit. Every rank sees the same (global) alpha.
    cg.connect_coefficients_slot([](double alpha, double) {
      if (!(alpha > 0.)) throw NegativeCurvature();
    });
    x = 0.;
    try
      {
        cg.solve(*matrix_, x, b, amg_);
      }
    catch (const NegativeCurvature &)
      {
        last_iterations_ = control.last_step();
        return false;
      }
    catch (const dealii::SolverControl::NoConvergence &)
      {
        last_iterations_ = control.last_step();
        return false;
      }
    last_iterations_ = control.last_step();
    return true;
  }
}  // namespace pscreep::aggregate_dem
