// Newton's linear system of a DistributedPack, gathered on every rank (docs/distributed.md,
// "Distributed Newton"). Each rank contributes the lower-triangle entries of its owned
// columns; every rank assembles the same matrix of the whole pack in the global numbering and
// solves it with the serial NewtonLinearSolver. Entries that do not depend on the partition
// give a matrix, a factorisation and a step with the same bits for any number of ranks.
#pragma once

#include "distributed_energy.h"

#include "../linear_solver.h"

#include <Eigen/SparseCore>

#include <memory>

namespace pscreep::aggregate_dem
{
  class GatheredNewtonSystem
  {
  public:
    explicit GatheredNewtonSystem(const LinearSolverParameters &settings) : settings_(settings) {}

    /// Gathers the Hessian entries of every rank into the lower triangle of the whole
    /// system (3 n unknowns, plus L under stress control) (collective).
    void assemble(const DistributedEnergy &energy, const std::vector<DistributedEnergy::HessianEntry> &owned,
                  bool stress);
    /// The whole gradient on every rank: the owned entries of `g` of every rank in global
    /// order, then its box entry under stress control (collective).
    void gather(const DistributedPack &pack, const Eigen::VectorXd &g, bool stress, Eigen::VectorXd &whole) const;

    /// The step -(H + mu I)^-1 g_whole, mu grown from 0 (or from the last shift) as the serial
    /// path does; `factorizations` counts every attempt. Returns mu. The same on every rank.
    double solve(const Eigen::VectorXd &g_whole, double stiffness_scale, Eigen::VectorXd &step,
                 unsigned int &factorizations, unsigned int &linear_iterations);
    /// The shift carried to the next Newton iteration (a tenth of the last), 0 to start afresh.
    void reset_shift() { last_shift_ = 0.; }
    std::string solver_name() const { return solver_ ? solver_->name() : ""; }

  private:
    LinearSolverParameters settings_;
    Eigen::SparseMatrix<double> H_;
    bool new_pattern_ = true;
    std::unique_ptr<NewtonLinearSolver> solver_;
    unsigned int solver_size_ = 0;  // unknowns the solver was chosen for
    double last_shift_ = 0.;
  };
}  // namespace pscreep::aggregate_dem
