// Equilibrium of a neighbourhood of a pack with the rest held: the local correction of creep
// stages (docs/aggregate_dem.md, "Creep stages"). When the chord steps with the reference
// factorisation stall, the residual is concentrated where a contact opened or closed or a
// sphere buckled. The spheres with the largest unbalanced forces, and `layers` layers of their
// neighbours in the neighbour list, are moved to equilibrium by Newton on their own Hessian
// (the principal sub-matrix of the full one, box and other spheres fixed), with the same
// Levenberg-Marquardt shifts, step cap and Armijo line search on the energy as the full
// Newton. Only the candidates of the moved spheres are evaluated, and the sub-Hessian is small
// (a few hundred spheres), so a correction costs a small fraction of one full factorisation.
#pragma once

#include "linear_solver.h"
#include "pack_energy.h"

#include <memory>
#include <vector>

namespace pscreep::aggregate_dem
{
  class LocalEquilibrium
  {
  public:
    struct Parameters
    {
      unsigned int layers = 2;           // neighbour layers around the seeds
      double seed_fraction = 0.1;        // seeds: unbalanced force above this times the largest
      unsigned int max_seeds = 64;       // the largest ones
      unsigned int max_iterations = 30;  // Newton iterations
    };
    struct Result
    {
      unsigned int spheres = 0, iterations = 0, factorizations = 0;
      bool converged = false;     // every moved sphere's force within the tolerance
      double largest_force = 0.;  // N, over the moved spheres at the end
    };

    explicit LocalEquilibrium(const Parameters &settings) : settings_(settings) {}

    /// Moves the neighbourhood of the largest forces of `g` (the gradient of the last
    /// evaluation of `energy` at `pack`) to equilibrium to `tolerance` (N), no sphere moving
    /// farther than `max_move` (m) per Newton step. On return the evaluations of `energy` are
    /// those of `pack` (its list rebuilt if a sphere moved half the skin).
    Result solve(PackEnergy &energy, SpherePack &pack, const ContactMemoryMap &memory, const Eigen::VectorXd &g,
                 double tolerance, double max_move);
    /// The moved spheres of the last solve, ascending.
    const std::vector<unsigned int> &spheres() const { return spheres_; }

  private:
    Parameters settings_;
    unsigned int n_ = 0;  // spheres of the pack
    double max_move_ = 0.;
    std::vector<unsigned int> spheres_;     // the neighbourhood, ascending
    std::vector<int> local_;                // per sphere of the pack: its index in spheres_, or -1
    std::vector<unsigned int> candidates_;  // the candidates of the neighbourhood, ascending
    std::unique_ptr<NewtonLinearSolver> solver_;
    // The sub-Hessian in a pattern kept while the same candidates are active.
    Eigen::SparseMatrix<double> H_;
    std::vector<int> slots_;    // the value index of every term, in assembly order
    std::vector<char> active_;  // per entry of candidates_: active when the pattern was built
    bool pattern_valid_ = false;

    void select(const PackEnergy &energy, unsigned int n, const Eigen::VectorXd &g, double tolerance);
    void collect_candidates(const PackEnergy &energy);
    /// The moved spheres' gradient (3 per sphere); returns its largest sphere force.
    double gradient(const PackEnergy &energy, Eigen::VectorXd &g) const;
    /// The moved spheres' rows and columns of the full Hessian (lower triangle); `new_pattern`:
    /// its pattern differs from the last call's.
    const Eigen::SparseMatrix<double> &hessian(const PackEnergy &energy, double &scale, bool &new_pattern);
    /// Calls term(row, column, value) for every term of the sub-Hessian, in assembly order.
    template <class Term>
    void for_each_term(const PackEnergy &energy, Term &&term) const;
    static bool active(const PackEnergy::Evaluation &e);  // carries a force or a stiffness
    bool same_active_contacts(const PackEnergy &energy) const;
    void build_pattern(const PackEnergy &energy);
    void limit(Eigen::VectorXd &step) const;
    /// Armijo backtracking along `step`; false if the energy never decreased.
    bool line_search(PackEnergy &energy, SpherePack &pack, const ContactMemoryMap &memory, const Eigen::VectorXd &g,
                     const Eigen::VectorXd &step, double u);
    /// Evaluates the neighbourhood at `pack` (rebuilding the list first if it is stale).
    void evaluate(PackEnergy &energy, const SpherePack &pack, const ContactMemoryMap &memory);
  };
}  // namespace pscreep::aggregate_dem
