// The elastic energy of a DistributedPack and its derivatives (docs/distributed.md). Each rank
// evaluates PackEnergy on its local pack (owned spheres and ghosts): every contact of an owned
// sphere is there, so the gradient and the Hessian rows of the owned spheres are complete
// without any communication, and the ghost rows are never used. A contact across two ranks is
// evaluated on both; it is counted (energy, wall forces, box terms) by the rank that owns its
// sphere of lower global index, so every global sum has each contact once.
// Every per-sphere sum runs over the sphere's contacts ordered by the partner's global index
// (walls last), and every global sum is DistributedPack::sum_over_spheres: the gradient, the
// energy and the FIRE trajectory are bitwise the same for any number of ranks.
#pragma once

#include "distributed_pack.h"

#include "../pack_energy.h"

#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <memory>

namespace pscreep::aggregate_dem
{
  class DistributedEnergy
  {
  public:
    /// `skin` in mean radii of the whole pack.
    DistributedEnergy(DistributedPack &pack, const ContactLaw &law, double skin);

    /// Ghosts to their owners' positions; if any rank's list is stale, new ghosts and a new
    /// neighbour list on every rank (collective).
    void update();
    /// New ghosts and a new neighbour list (collective).
    void rebuild();
    /// Evaluates the local candidates at the local positions.
    void evaluate(bool with_energy);

    /// The box axes the unknown of stress control moves (default: all three, the cube).
    void set_box_axes(const BoxAxes &axes) { axes_ = axes; }
    const BoxAxes &box_axes() const { return axes_; }

    /// U (+ p_c V), the global sum (collective).
    double energy(bool stress, double p_c) const;
    /// dU/dx of the owned spheres (3 each) and, under stress control, the global
    /// d(U + p_c L^3)/dL as the last entry (collective).
    void gradient(bool stress, double p_c, Eigen::VectorXd &g) const;
    /// Max over all spheres of |g_i| (collective).
    double max_sphere_force(const Eigen::VectorXd &g) const;
    /// Total force on each wall (collective).
    std::array<double, n_walls> wall_forces() const;
    /// The mean normal stress (collective): the wall pressure (p_x + p_y + p_z)/3, or in a
    /// periodic cell the contact virial sum N d / (3 V) (collective).
    double pressure() const;
    /// sigma_xx, sigma_yy, sigma_zz (collective): the wall forces per face area, or the virial.
    Eigen::Vector3d axis_stress() const;

    /// The Hessian rows of the owned spheres (pairs: k n n^T, minus (N/d)(I - n n^T) if
    /// `full`; walls), plus `shift` on the diagonal, into `H` (pattern rebuilt when the list
    /// changed). Under stress control also the box column restricted to the owned rows,
    /// `box_column` = d^2 U / dx dL, and the global d^2(U + p_c L^3)/dL^2 (collective).
    void hessian(bool stress, double p_c, bool full, double shift, dealii::TrilinosWrappers::SparseMatrix &H,
                 dealii::TrilinosWrappers::MPI::Vector &box_column, double &box_diagonal);
    /// One entry of the lower triangle of the Hessian, in the global numbering (3 g + c per
    /// sphere, the box side L last under stress control).
    struct HessianEntry
    {
      unsigned int row = 0, column = 0;
      double value = 0.;
    };
    /// The lower-triangle entries of the owned spheres' columns: the same terms as hessian()
    /// (without a shift), each sphere's diagonal block summed over its contacts in the order of
    /// the partner's global index, so that every entry has the same bits for any number of
    /// ranks. Under stress control the first rank adds the (L, L) entry (collective).
    void hessian_entries(bool stress, double p_c, bool full, std::vector<HessianEntry> &entries);
    /// Largest diagonal stiffness of the owned rows over all ranks (N/m), of the last hessian().
    double stiffness_scale() const { return stiffness_scale_; }

    /// Contact stiffness sum of each owned sphere (N/m).
    void sphere_stiffness(std::vector<double> &k) const;
    /// Sum over the counted contacts of k d^2 (d the stretch along the moved axes): the
    /// stiffness of the affine (box) mode (collective).
    double affine_stiffness() const;

    DistributedPack &pack() { return pack_; }
    const DistributedPack &pack() const { return pack_; }
    const PackEnergy &local() const { return *energy_; }
    /// Counts rebuilds on which any rank's pairs changed.
    unsigned long pattern_version() const { return pattern_version_; }

  private:
    DistributedPack &pack_;
    ContactLaw law_;
    double skin_;  // m
    std::unique_ptr<PackEnergy> energy_;
    std::vector<char> counted_;        // per local candidate
    std::vector<std::uint64_t> keys_;  // the local candidates in global indices
    unsigned long pattern_version_ = 0, hessian_pattern_ = ~0ul;
    double stiffness_scale_ = 1.;
    BoxAxes axes_ = all_axes();
    /// Wall w is an upper wall on a moved axis.
    bool moves_wall(unsigned int w) const { return w % 2 == 1 && axes_[w / 2] != 0.; }
    void classify_candidates();
    // Per owned sphere, its candidates in the order of the partner's global index (walls after
    // the spheres, by wall), as CSR: all of them (the gradient, the stiffness), and those it
    // counts in the global sums.
    struct Incidence
    {
      unsigned int candidate;
      double sign;  // +1: the sphere is i of the candidate (or on the wall), -1: it is j
    };
    std::vector<unsigned int> incident_begin_;
    std::vector<Incidence> incident_;
    // Per owned sphere, some of its candidates in the same order (CSR).
    struct SphereLists
    {
      std::vector<unsigned int> begin, candidates;
      void clear();
      void close_sphere() { begin.push_back(candidates.size()); }
    };
    SphereLists counted_lists_;     // the candidates each sphere counts in the global sums
    SphereLists upper_wall_lists_;  // the counted ones on an upper wall (dH/dL)
    SphereLists crossing_lists_;    // the counted periodic pairs through a face (dH/dL)
    /// sum_over_spheres of terms[i] = the sum of term(k) over `lists` of owned sphere i, in order.
    template <typename Term>
    double sum_over(const SphereLists &lists, const Term &term) const;
    template <typename Term>
    double counted_sum(const Term &term) const
    {
      return sum_over(counted_lists_, term);
    }
    /// The upper walls' force: counted_sum of the force of the candidates on an upper wall,
    /// over their own lists (bitwise: the other candidates would add +0 to each sphere's term).
    double upper_wall_force() const;
    /// dU/dL at fixed x: minus the upper walls' force, or in a periodic cell the sum of
    /// -N n.s over the pairs through a face (collective).
    double box_derivative() const;
    /// The global sum of s^T K s over the pairs through a face (collective).
    double crossing_curvature(bool full) const;
    /// The sparsity pattern of the owned rows.
    void build_pattern(dealii::TrilinosWrappers::SparseMatrix &H) const;
  };
}  // namespace pscreep::aggregate_dem
