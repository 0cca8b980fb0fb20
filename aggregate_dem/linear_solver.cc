#include "linear_solver.h"

#include "../common/blas_threads.h"
#include "../common/input_error.h"

#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>

#include <cmath>

#include <omp.h>

namespace pscreep::aggregate_dem
{
  namespace
  {
    using SparseMatrix = Eigen::SparseMatrix<double>;

    /// A sparse direct factorisation (Eigen's interface): the symbolic analysis is redone only
    /// when the pattern changed.
    template <class Factorization>
    class DirectSolver : public NewtonLinearSolver
    {
    public:
      bool factorize(const SparseMatrix &H, double shift, bool new_pattern) override
      {
        if (new_pattern || !analyzed_)
          {
            factorization_.analyzePattern(H);
            analyzed_ = true;
          }
        factorization_.setShift(shift);
        factorization_.factorize(H);
        return factorization_.info() == Eigen::Success && positive_definite();
      }
      bool solve(const Eigen::VectorXd &b, Eigen::VectorXd &x) override
      {
        x = factorization_.solve(b);
        return factorization_.info() == Eigen::Success && x.allFinite();
      }

    protected:
      Factorization factorization_;
      bool analyzed_ = false;
      /// A successful factorisation that is still not positive definite (LDL^T: a pivot <= 0).
      virtual bool positive_definite() const { return true; }
    };

    class CholmodSolver : public DirectSolver<Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower>>
    {
    public:
      // CHOLMOD parallelises parts of its numeric factorisation with OpenMP, with a thread
      // count fixed at compile time (4) that omp_set_num_threads does not override. One
      // thread: the idle workers' futex wake-ups cost a fifth of a 1000-sphere preparation
      // (perf), and one thread keeps the factorisation independent of the machine (bitwise
      // results). No active parallel level is the one limit a num_threads clause obeys.
      CholmodSolver()
      {
        omp_set_num_threads(1);
        omp_set_max_active_levels(0);
        // Without this a "one-thread" run used both cores and spent a fifth of its time
        // spinning in the kernel (OpenBLAS's pthreads ignore OpenMP).
        hold_blas_at_one_thread();
        factorization_.cholmod().print = 0;  // "not positive definite" is an answer here, not a warning
      }
      std::string name() const override { return "cholmod"; }
    };

    class SimplicialSolver : public DirectSolver<Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower>>
    {
    public:
      std::string name() const override { return "ldlt"; }

    private:
      bool positive_definite() const override { return (factorization_.vectorD().array() > 0.).all(); }
    };

    /// CG on H + shift I, preconditioned by an incomplete Cholesky factorisation (Eigen's
    /// IncompleteCholesky: threshold fill, AMD ordering, diagonal scaling).
    class PcgSolver : public NewtonLinearSolver
    {
    public:
      explicit PcgSolver(const LinearSolverParameters &s) : settings_(s) {}
      std::string name() const override { return "pcg"; }
      bool factorize(const SparseMatrix &H, double shift, bool) override
      {
        A_ = H;
        for (int c = 0; c < A_.cols(); ++c) A_.valuePtr()[A_.outerIndexPtr()[c]] += shift;
        ic_.compute(A_);
        return ic_.info() == Eigen::Success;
      }
      bool solve(const Eigen::VectorXd &b, Eigen::VectorXd &x) override
      {
        const auto A = A_.selfadjointView<Eigen::Lower>();
        x.setZero(b.size());
        Eigen::VectorXd r = b, z = ic_.solve(r), p = z, Ap(b.size());
        double rz = r.dot(z);
        const double target = settings_.relative_tolerance * b.norm();
        iterations_ = 0;
        if (b.norm() == 0.) return true;
        while (iterations_ < settings_.max_iterations)
          {
            ++iterations_;
            Ap.noalias() = A * p;
            const double curvature = p.dot(Ap);
            if (!(curvature > 0.)) return false;  // negative curvature: H + shift I is indefinite
            const double step = rz / curvature;
            x += step * p;
            r -= step * Ap;
            if (r.norm() <= target) return x.allFinite();
            z = ic_.solve(r);
            const double rz_new = r.dot(z);
            p = z + (rz_new / rz) * p;
            rz = rz_new;
          }
        return false;
      }
      unsigned int last_iterations() const override { return iterations_; }

    private:
      LinearSolverParameters settings_;
      SparseMatrix A_;
      Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>> ic_;
      unsigned int iterations_ = 0;
    };
  }  // namespace

  double next_shift(double mu, double scale) { return mu == 0. ? 1e-8 * scale : 10. * mu; }

  double factorize_shifted(NewtonLinearSolver &solver, const Eigen::SparseMatrix<double> &H, double scale,
                           bool new_pattern, double mu_start, unsigned int &factorizations, double hint)
  {
    for (double mu = mu_start; mu <= 1e3 * scale; mu = next_shift(mu, scale))
      {
        ++factorizations;
        if (solver.factorize(H, mu, new_pattern)) return mu;
        new_pattern = false;
        if (mu == 0. && hint > 1e-8 * scale) mu = hint / 10.;  // next_shift makes it the hint
      }
    throw ConvergenceError("equilibrium: the shifted Hessian could not be factorised; "
                           "the pack may have lost all contacts (check the pressures)");
  }

  double shifted_newton_step(NewtonLinearSolver &solver, const Eigen::SparseMatrix<double> &H, double scale,
                             bool new_pattern, double &last_shift, const Eigen::VectorXd &g, Eigen::VectorXd &step,
                             unsigned int &factorizations, unsigned int &linear_iterations)
  {
    double mu = last_shift > 1e-7 * scale ? last_shift : 0.;
    for (bool first = true;; first = false)
      {
        mu = factorize_shifted(solver, H, scale, new_pattern && first, mu, factorizations, first ? last_shift : 0.);
        const bool solved = solver.solve(-g, step);
        linear_iterations += solver.last_iterations();
        if (solved) break;
        // An iterative solve met negative curvature that the preconditioner did not reveal.
        mu = next_shift(mu, scale);
      }
    last_shift = 0.1 * mu;
    return mu;
  }

  std::unique_ptr<NewtonLinearSolver> create_linear_solver(const LinearSolverParameters &s, unsigned int n_dofs,
                                                           bool periodic)
  {
    std::string method = s.method;
    if (method == "auto")
      method = n_dofs > s.iterative_threshold ? "pcg" : !periodic && n_dofs < s.direct_threshold ? "ldlt" : "cholmod";
    if (method == "cholmod") return std::make_unique<CholmodSolver>();
    if (method == "ldlt") return std::make_unique<SimplicialSolver>();
    if (method == "pcg") return std::make_unique<PcgSolver>(s);
    throw InputError("Equilibrium/Linear solver: unknown method '" + s.method + "' (auto, cholmod, ldlt, pcg)");
  }
}  // namespace pscreep::aggregate_dem
