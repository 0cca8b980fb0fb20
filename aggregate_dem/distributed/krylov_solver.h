// The distributed linear solve of a Newton step: conjugate gradients preconditioned by
// smoothed-aggregation algebraic multigrid (Trilinos ML through deal.II), with the three rigid
// translations as the near-null space. Negative curvature (CG's step length alpha <= 0) or no
// convergence within the iteration limit is reported as failure, so that the caller shifts
// the matrix (Levenberg-Marquardt), as the serial direct path does for a failed Cholesky.
#pragma once

#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

namespace pscreep::aggregate_dem
{
  class AmgConjugateGradient
  {
  public:
    AmgConjugateGradient(double relative_tolerance, unsigned int max_iterations)
        : relative_tolerance_(relative_tolerance), max_iterations_(max_iterations)
    {
    }
    /// Builds the multigrid hierarchy of H (3 unknowns per sphere, x y z in turn).
    void initialize(const dealii::TrilinosWrappers::SparseMatrix &H);
    /// x = H^-1 b; false on negative curvature or no convergence.
    bool solve(const dealii::TrilinosWrappers::MPI::Vector &b, dealii::TrilinosWrappers::MPI::Vector &x);
    unsigned int last_iterations() const { return last_iterations_; }

  private:
    double relative_tolerance_;
    unsigned int max_iterations_;
    const dealii::TrilinosWrappers::SparseMatrix *matrix_ = nullptr;
    dealii::TrilinosWrappers::PreconditionAMG amg_;
    unsigned int last_iterations_ = 0;
  };
}  // namespace pscreep::aggregate_dem
