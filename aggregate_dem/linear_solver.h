// The linear solve of a Newton step, (H + mu I) dx = -g, behind one interface, so that the
// equilibrium solver does not care whether it is direct or iterative (and a distributed
// backend can be added as one more implementation). H is given by its lower triangle.
//  - "cholmod":  supernodal sparse Cholesky (CHOLMOD, METIS/AMD ordering chosen by CHOLMOD);
//                the symbolic analysis is kept while the sparsity pattern is unchanged.
//  - "ldlt":     Eigen's simplicial LDL^T (AMD); small packs, and the reference path.
//  - "pcg":      conjugate gradients preconditioned by an incomplete Cholesky factorisation;
//                for large packs. Negative curvature (p^T H p <= 0) reports the matrix as
//                indefinite, exactly as a failed Cholesky does, so the caller shifts it.
//  - "auto":     ldlt below 3000 unknowns (supernodes do not pay off there), cholmod up to
//                `Iterative solver threshold` unknowns, pcg above; in a periodic cell cholmod
//                from the smallest cell (at 1000 spheres: 8.4 s against ldlt's 19.4 s).
#pragma once

#include <Eigen/SparseCore>

#include <memory>
#include <string>

namespace pscreep::aggregate_dem
{
  class NewtonLinearSolver
  {
  public:
    virtual ~NewtonLinearSolver() = default;
    virtual std::string name() const = 0;
    /// Prepares H + shift I (factorises or builds the preconditioner). `new_pattern`: the
    /// sparsity pattern differs from the last call. False if H + shift I is not positive
    /// definite (as far as the method can tell before solving).
    virtual bool factorize(const Eigen::SparseMatrix<double> &H, double shift, bool new_pattern) = 0;
    /// x = (H + shift I)^-1 b with the last factorisation. False on negative curvature or if
    /// an iterative method did not converge.
    virtual bool solve(const Eigen::VectorXd &b, Eigen::VectorXd &x) = 0;
    /// Inner iterations of the last solve (1 for direct methods).
    virtual unsigned int last_iterations() const { return 1; }
  };

  struct LinearSolverParameters
  {
    std::string method = "auto";                // auto | cholmod | ldlt | pcg
    unsigned int direct_threshold = 3000;       // unknowns below which "auto" takes ldlt
    unsigned int iterative_threshold = 600000;  // unknowns above which "auto" takes pcg
    double relative_tolerance = 1e-10;          // of pcg: |r| <= tol |b|
    unsigned int max_iterations = 5000;         // of pcg
  };

  /// The next Levenberg-Marquardt shift after mu failed: 1e-8 `scale` after 0, else 10 mu.
  double next_shift(double mu, double scale);
  /// Factorises H + mu I from mu = `mu_start`, growing mu (0, then 1e-8 scale, tenfold) until
  /// the factorisation is positive definite (Levenberg-Marquardt); returns the mu used. A
  /// `hint` > 0 is the shift tried after the unshifted attempt. Throws ConvergenceError when no
  /// shift up to 1e3 `scale` helps. Counts every attempt in `factorizations`.
  double factorize_shifted(NewtonLinearSolver &solver, const Eigen::SparseMatrix<double> &H, double scale,
                           bool new_pattern, double mu_start, unsigned int &factorizations, double hint = 0.);

  /// Newton's step -(H + mu I)^-1 g: unshifted first, or, right after a shifted iteration,
  /// from `last_shift` (consecutive iterations of a rearranging pack need similar shifts; the
  /// unshifted attempt fails again in most cases); mu grown until the solve succeeds. Returns mu
  /// and sets `last_shift` to a tenth of it. Counts factorisations and linear iterations.
  double shifted_newton_step(NewtonLinearSolver &solver, const Eigen::SparseMatrix<double> &H, double scale,
                             bool new_pattern, double &last_shift, const Eigen::VectorXd &g, Eigen::VectorXd &step,
                             unsigned int &factorizations, unsigned int &linear_iterations);

  /// The solver of `settings.method` for a system of n_dofs unknowns (of a periodic cell: "auto"
  /// skips ldlt, whose factor of the cell's wrapped contact graph fills too much).
  std::unique_ptr<NewtonLinearSolver> create_linear_solver(const LinearSolverParameters &settings, unsigned int n_dofs,
                                                           bool periodic = false);
}  // namespace pscreep::aggregate_dem
