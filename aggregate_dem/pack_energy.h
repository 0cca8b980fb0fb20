// The elastic energy of a sphere pack and its derivatives, evaluated contact by contact over a
// Verlet neighbour list (pairs closer than r_i + r_j + skin, spheres within r + skin of a
// wall). Equilibrium is a minimum of
//   strain control (box lengths given):      U(x)
//   stress control (sigma on the box axes):  U(x, c) + sigma V   (c is the last unknown)
// where c is the common length of the box axes the solve moves (set_box_axes; the isostatic
// cube by default: U(x, L) + p_c L^3) and V = L_x L_y L_z with the other lengths held.
// In a periodic cell a pair's separation is x_j - x_i + L s (per axis) with the image shift s
// of the list (fixed until the next rebuild), so U depends on c through the pairs that cross
// a moved face, as it does through the upper walls in a box.
// The contacts are evaluated in parallel, each into its own slot; every sum (energy,
// gradient, Hessian) is then taken serially in candidate order, so the result does not depend
// on the number of threads. The Hessian is assembled into a sparsity pattern built once per
// neighbour list (lower triangle, compressed columns): no sorting per iteration.
#pragma once

#include "contacts.h"

#include <Eigen/SparseCore>

#include <array>
#include <cstdint>
#include <vector>

namespace pscreep::aggregate_dem
{
  class PackEnergy
  {
  public:
    /// `skin` in mean radii.
    PackEnergy(const ContactLaw &law, double skin);

    /// One neighbour of the list: pair (i, j) or sphere i and wall j - n, with its memory.
    struct Candidate
    {
      unsigned int i = 0, j = 0;
      bool wall = false;
      bool crossing = false;                            // periodic pair through a face: shift != 0
      Eigen::Vector3d shift = Eigen::Vector3d::Zero();  // image shift s of the pair
      double E_star = 0., r_ij = 0.;
      ContactMemory memory;
    };
    /// The state of one candidate at the last evaluation.
    struct Evaluation
    {
      Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // from i towards j (or the wall)
      double distance = 0., force = 0., stiffness = 0., energy = 0.;
    };

    /// The box axes that the unknown of stress control moves (default: all three, the cube).
    void set_box_axes(const BoxAxes &axes);
    const BoxAxes &box_axes() const { return axes_; }

    /// Rebuilds the neighbour list at the positions of `pack`.
    void rebuild(const SpherePack &pack, const ContactMemoryMap &memory);
    /// Takes the neighbour list of `source` (built at the same positions as `pack`) and only
    /// refreshes the contact memories from `memory`: the same list as rebuild(pack, memory),
    /// without the cell search, and the Hessian pattern is kept when the pairs are the same.
    void adopt_list(const PackEnergy &source, const ContactMemoryMap &memory, const SpherePack &pack);
    /// True when a sphere (with the box change) has moved half the skin since the rebuild.
    /// With moves measured from the affine map, true when some sphere's move away from
    /// x_built L / L_built could let a pair outside the list touch (stale_after_affine_map).
    bool stale(const SpherePack &pack) const;
    /// Measure the moves from the box's affine map of the rebuilt positions (off: from the
    /// positions themselves). A loading step then rebuilds the list when the pack rearranges,
    /// not whenever the box side has shrunk by half the skin over the far spheres' distance
    /// from the origin. The contact sums do not depend on when the list was rebuilt, but the
    /// Hessian's pattern does (its open candidates), so this is the distributed solver's setting.
    void measure_moves_from_affine_map(bool on) { affine_moves_ = on; }
    /// Rebuilds if stale (or never built).
    void update(const SpherePack &pack, const ContactMemoryMap &memory);
    /// Counts rebuilds whose pairs differ from the previous list (the Hessian pattern changed).
    unsigned long pattern_version() const { return pattern_version_; }

    /// Evaluates every candidate at the positions of `pack` (in parallel).
    void evaluate(const SpherePack &pack, bool with_energy);
    /// Evaluates only the candidates `which` (serially; the others keep their evaluation):
    /// the same numbers as evaluate() gives them.
    void evaluate(const SpherePack &pack, const std::vector<unsigned int> &which, bool with_energy);
    /// U, plus sigma V under stress control (sigma = p_c).
    double energy(const SpherePack &pack, bool stress, double p_c) const;
    /// The energy of the candidates `which`, added in that order.
    double energy_of(const std::vector<unsigned int> &which) const;
    /// dU/dx (3 per sphere) and, under stress control, d(U + sigma V)/dc as the last entry.
    void gradient(const SpherePack &pack, bool stress, double p_c, Eigen::VectorXd &g) const;
    /// dU/dx_i of one sphere (bitwise the entry of gradient()).
    Eigen::Vector3d sphere_gradient(unsigned int i) const;
    /// Appends the candidates sphere i belongs to (candidate order) to `out`.
    void incident_candidates(unsigned int i, std::vector<unsigned int> &out) const;
    /// The 3x3 stiffness of a pair contact, k n n^T - (N/d)(I - n n^T) (the second term only if `full`).
    static Eigen::Matrix3d pair_block(const Evaluation &e, double stiffness, bool full);
    /// k d'^2 of a contact, its share of the stiffness of the affine strain of the moved axes
    /// a (FIRE's box mass): d' = d (n . a n), the normal stretch (d itself for the cube).
    static double affine_stiffness(const Evaluation &e, const BoxAxes &axes);
    /// Lower triangle of the Hessian: pair blocks k_n n n^T - (N/d)(I - n n^T) (without the
    /// second, destabilising term unless `full`), wall terms, p_c terms, and a regularising
    /// shift of 1e-9 of the largest stiffness on every unknown (rattlers stay regular).
    /// `incipient_gap` (m, > 0 only for the reference of chord steps): candidates that carry
    /// no force but are closer than this to touching contribute the stiffness they will have
    /// at first touch, so that a rattler resting on a wall or a neighbour is not a free mode
    /// (it would take a huge step from the first small force).
    const Eigen::SparseMatrix<double> &hessian(const SpherePack &pack, bool stress, double p_c, bool full,
                                               double incipient_gap = 0.);
    /// Largest diagonal stiffness of the last Hessian (N/m): the scale of shifts.
    double stiffness_scale() const { return stiffness_scale_; }

    /// Total force on each wall (N), from the last evaluation (zero in a periodic cell).
    std::array<double, n_walls> wall_forces() const;
    /// The mean normal stress (Pa, compression positive), from the last evaluation: the wall
    /// forces over the six faces, or in a periodic cell the contact virial sum N d / (3 V).
    double pressure(const SpherePack &pack) const;
    /// The normal stresses sigma_xx, sigma_yy, sigma_zz (Pa): the wall forces on each pair of
    /// faces over their area, or the virial's diagonal.
    Eigen::Vector3d axis_stress(const SpherePack &pack) const;
    /// Sum of the contact stiffnesses of each sphere (N/m), from the last evaluation, into `k`.
    void sphere_stiffness(std::vector<double> &k) const;

    const std::vector<Candidate> &candidates() const { return candidates_; }
    const std::vector<Evaluation> &evaluations() const { return evaluations_; }
    /// N n of each candidate (zero if open), from the last evaluation: what the gradient adds.
    const std::vector<Eigen::Vector3d> &force_vectors() const { return force_vectors_; }
    /// dN/dh of each candidate (zero if open), from the last evaluation.
    const std::vector<double> &stiffnesses() const { return stiffnesses_; }
    static unsigned int n_dofs(const SpherePack &pack, bool stress) { return 3 * pack.size() + (stress ? 1 : 0); }

  private:
    double incipient_stiffness(const Candidate &c) const;
    /// Wall w is an upper wall on a moved axis: it follows the box unknown.
    bool moves_wall(unsigned int w) const { return w % 2 == 1 && axes_[w / 2] != 0.; }
    void evaluate_candidate(const SpherePack &pack, std::size_t k, bool with_energy);
    Candidate new_candidate(const SpherePack &pack, const ContactMemoryMap &memory,
                            ContactMemoryMap::AscendingLookup &lookup, unsigned int i, unsigned int j) const;
    ContactLaw law_;
    double skin_;
    std::vector<Candidate> candidates_;
    std::vector<Evaluation> evaluations_;
    std::vector<std::uint64_t> keys_;
    std::vector<Eigen::Vector3d> built_at_;
    Eigen::Vector3d built_box_ = Eigen::Vector3d::Zero();
    double built_half_skin_ = 0., built_max_radius_ = 0.;
    BoxAxes axes_ = all_axes();
    bool affine_moves_ = false;
    bool stale_after_affine_map(const SpherePack &pack) const;
    // Per sphere, the candidates it belongs to (CSR, candidate order): parallel gathers.
    struct Incidence
    {
      unsigned int candidate;
      double sign;  // +1: the sphere is i of the pair (or the sphere on a wall), -1: it is j
    };
    // N n and dN/dh per candidate, from the last evaluation: the per-sphere gathers read
    // these compact arrays, not the whole evaluations.
    std::vector<Eigen::Vector3d> force_vectors_;
    std::vector<double> stiffnesses_;
    std::vector<unsigned int> incident_begin_;
    std::vector<Incidence> incident_;
    std::vector<unsigned int> upper_walls_;  // the candidates on an upper wall, in order: dH/dL
    std::vector<unsigned int> crossing_;     // the periodic pairs through a face, in order: dH/dL
    void build_incidence(unsigned int n);
    unsigned long pattern_version_ = 0;

    // Hessian pattern and where each term goes in its value array.
    Eigen::SparseMatrix<double> hessian_;
    unsigned long hessian_version_ = ~0ul;
    bool hessian_stress_ = false;
    std::vector<std::array<int, 6>> diagonal_block_;     // per sphere: lower entries (a >= b)
    std::vector<std::array<int, 9>> coupling_block_;     // per candidate pair: rows j, columns i
    std::vector<int> box_coupling_;                      // per candidate: (L, upper-wall dof), or -1
    std::vector<std::array<int, 6>> crossing_coupling_;  // per crossing_ entry: (L, dofs of i then j)
    int box_diagonal_ = -1;
    double stiffness_scale_ = 1.;
    void build_pattern(const SpherePack &pack, bool stress);
  };
}  // namespace pscreep::aggregate_dem
