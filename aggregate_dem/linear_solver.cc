#include "linear_solver.h"

#include "../common/input_error.h"

#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>

#include <cmath>

#include <omp.h>

namespace pscreep
{
  namespace
  {
    using SparseMatrix = Eigen::SparseMatrix<double>;

    class CholmodSolver : public NewtonLinearSolver
    {
    public:
      // CHOLMOD parallelises parts of its numeric factorisation with OpenMP. One thread: on
      // a shared or oversubscribed machine OpenMP's spinning barriers cost more than they
      // gain on these sizes, and one thread keeps the factorisation independent of the
      // thread count (bitwise results).
      CholmodSolver()
      {
        omp_set_num_threads(1);
        llt_.cholmod().print = 0;  // "not positive definite" is an answer here, not a warning
      }
      std::string name() const override { return "cholmod"; }
      bool factorize(const SparseMatrix &H, double shift, bool new_pattern) override
      {
        if (new_pattern || !analyzed_)
          {
            llt_.analyzePattern(H);
            analyzed_ = true;
          }
        llt_.setShift(shift);
        llt_.factorize(H);
        return llt_.info() == Eigen::Success;
      }
      bool solve(const Eigen::VectorXd &b, Eigen::VectorXd &x) override
      {
        x = llt_.solve(b);
        return llt_.info() == Eigen::Success && x.allFinite();
      }

    private:
      Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> llt_;
      bool analyzed_ = false;
    };

    class SimplicialSolver : public NewtonLinearSolver
    {
    public:
      std::string name() const override { return "ldlt"; }
      bool factorize(const SparseMatrix &H, double shift, bool new_pattern) override
      {
        if (new_pattern || !analyzed_)
          {
            ldlt_.analyzePattern(H);
            analyzed_ = true;
          }
        ldlt_.setShift(shift);
        ldlt_.factorize(H);
        return ldlt_.info() == Eigen::Success && (ldlt_.vectorD().array() > 0.).all();
      }
      bool solve(const Eigen::VectorXd &b, Eigen::VectorXd &x) override
      {
        x = ldlt_.solve(b);
        return ldlt_.info() == Eigen::Success && x.allFinite();
      }

    private:
      Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower> ldlt_;
      bool analyzed_ = false;
    };

    /// CG on H + shift I, preconditioned by an incomplete Cholesky factorisation (Eigen's
    /// IncompleteCholesky: threshold fill, AMD ordering, diagonal scaling).
    class PcgSolver : public NewtonLinearSolver
    {
    public:
      explicit PcgSolver(const LinearSolverSettings &s) : settings_(s) {}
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
      LinearSolverSettings settings_;
      SparseMatrix A_;
      Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>> ic_;
      unsigned int iterations_ = 0;
    };
  }  // namespace

  std::unique_ptr<NewtonLinearSolver> create_linear_solver(const LinearSolverSettings &s, unsigned int n_dofs)
  {
    std::string method = s.method;
    if (method == "auto")
      method = n_dofs > s.iterative_threshold ? "pcg" : (n_dofs < s.direct_threshold ? "ldlt" : "cholmod");
    if (method == "cholmod") return std::make_unique<CholmodSolver>();
    if (method == "ldlt") return std::make_unique<SimplicialSolver>();
    if (method == "pcg") return std::make_unique<PcgSolver>(s);
    throw InputError("Equilibrium/Linear solver: unknown method '" + s.method + "' (auto, cholmod, ldlt, pcg)");
  }
}  // namespace pscreep
