#include "pack_energy.h"

#include "cell_list.h"
#include "parallel.h"

#include <algorithm>
#include <cmath>

namespace pscreep::aggregate_dem
{
  namespace
  {
    // Index of (a, b), a >= b, in the 6 lower entries of a 3x3 block, column by column.
    constexpr int lower_index(int a, int b) { return b == 0 ? a : (b == 1 ? 2 + a : 5); }
  }  // namespace

  PackEnergy::PackEnergy(const ContactLaw &law, double skin) : law_(law), skin_(skin) {}

  void PackEnergy::set_box_axes(const BoxAxes &axes)
  {
    if (axes == axes_) return;
    axes_ = axes;
    ++pattern_version_;  // the box row couples other walls and crossing pairs
  }

  void PackEnergy::rebuild(const SpherePack &pack, const ContactMemoryMap &memory)
  {
    const unsigned int n = pack.size();
    const double skin = skin_ * pack.mean_radius();
    const CellList cells(pack, skin);
    // The candidates of each chunk of spheres (partners j > i ascending, then the walls), in
    // parallel; joined in chunk order they are in sphere order for any number of threads.
    std::vector<std::vector<Candidate>> chunk(chunk_count(n, sphere_grain));
    parallel_chunks(n, sphere_grain, [&](std::size_t c, std::size_t begin, std::size_t end) {
      std::vector<unsigned int> partners;
      ContactMemoryMap::AscendingLookup lookup(memory, begin);  // the chunk's keys ascend
      for (std::size_t i = begin; i < end; ++i)
        {
          cells.partners(i, partners);
          for (unsigned int j : partners) chunk[c].push_back(new_candidate(pack, memory, lookup, i, j));
          for (unsigned int w = 0; w < (pack.periodic() ? 0 : n_walls); ++w)
            if (wall_distance(pack, i, w, nullptr) < pack.radius[i] + skin)
              chunk[c].push_back(new_candidate(pack, memory, lookup, i, n + w));
        }
    });
    candidates_.clear();
    for (const auto &c : chunk) candidates_.insert(candidates_.end(), c.begin(), c.end());
    std::vector<std::uint64_t> keys(candidates_.size());
    for (std::size_t k = 0; k < candidates_.size(); ++k)
      keys[k] = ContactMemoryMap::key(candidates_[k].i, candidates_[k].j);
    if (keys != keys_ || hessian_.rows() == 0) ++pattern_version_;
    keys_.swap(keys);
    evaluations_.assign(candidates_.size(), Evaluation());
    force_vectors_.assign(candidates_.size(), Eigen::Vector3d::Zero());
    stiffnesses_.assign(candidates_.size(), 0.);
    built_at_ = pack.position;
    built_box_ = pack.box;
    built_half_skin_ = 0.5 * skin;
    built_max_radius_ = n > 0 ? pack.max_radius() : 0.;
    build_incidence(n);
  }

  PackEnergy::Candidate PackEnergy::new_candidate(const SpherePack &pack, const ContactMemoryMap &memory,
                                                  ContactMemoryMap::AscendingLookup &lookup, unsigned int i,
                                                  unsigned int j) const
  {
    Candidate c;
    c.i = i;
    c.j = j;
    c.wall = j >= pack.size();
    c.E_star = law_.modulus(c.wall);
    c.r_ij = equivalent_radius(pack, i, j, c.wall);
    if (!c.wall && pack.periodic())
      {
        c.shift = pack.image_shift(i, j);
        c.crossing = !c.shift.isZero();
      }
    const ContactMemory *m = lookup.find(i, j);
    c.memory = m ? *m : memory.new_contact(pack, i, j, law_);
    return c;
  }

  void PackEnergy::build_incidence(unsigned int n)
  {
    // Candidate order within each sphere: the per-sphere sums below add in the order of a
    // serial pass over the candidates, so they are bitwise the same as one.
    incident_begin_.assign(n + 1, 0);
    for (const Candidate &c : candidates_)
      {
        ++incident_begin_[c.i + 1];
        if (!c.wall) ++incident_begin_[c.j + 1];
      }
    for (unsigned int i = 0; i < n; ++i) incident_begin_[i + 1] += incident_begin_[i];
    incident_.resize(incident_begin_[n]);
    std::vector<unsigned int> next(incident_begin_.begin(), incident_begin_.end() - 1);
    for (unsigned int k = 0; k < candidates_.size(); ++k)
      {
        const Candidate &c = candidates_[k];
        incident_[next[c.i]++] = {k, 1.};
        if (!c.wall) incident_[next[c.j]++] = {k, -1.};
      }
    upper_walls_.clear();
    for (unsigned int k = 0; k < candidates_.size(); ++k)
      if (candidates_[k].wall && (candidates_[k].j - n) % 2 == 1) upper_walls_.push_back(k);
    crossing_.clear();
    for (unsigned int k = 0; k < candidates_.size(); ++k)
      if (candidates_[k].crossing) crossing_.push_back(k);
  }

  void PackEnergy::adopt_list(const PackEnergy &source, const ContactMemoryMap &memory, const SpherePack &pack)
  {
    if (source.keys_ != keys_ || hessian_.rows() == 0) ++pattern_version_;
    candidates_ = source.candidates_;
    keys_ = source.keys_;
    for (Candidate &c : candidates_) c.memory = memory.find_or_new(pack, c.i, c.j, law_);
    evaluations_.assign(candidates_.size(), Evaluation());
    force_vectors_.assign(candidates_.size(), Eigen::Vector3d::Zero());
    stiffnesses_.assign(candidates_.size(), 0.);
    built_at_ = source.built_at_;
    built_box_ = source.built_box_;
    built_half_skin_ = source.built_half_skin_;
    built_max_radius_ = source.built_max_radius_;
    incident_begin_ = source.incident_begin_;
    incident_ = source.incident_;
    upper_walls_ = source.upper_walls_;
    crossing_ = source.crossing_;
  }

  bool PackEnergy::stale(const SpherePack &pack) const
  {
    if (built_at_.size() != pack.size()) return true;
    if (affine_moves_) return stale_after_affine_map(pack);
    const double box_move = (pack.box - built_box_).cwiseAbs().maxCoeff();
    // Some sphere's move + box_move > half the skin iff the largest one's is; the root of the
    // largest square is the largest root.
    const double largest = std::sqrt(parallel_max(
      pack.size(), sphere_grain, [&](std::size_t i) { return (pack.position[i] - built_at_[i]).squaredNorm(); }));
    return largest + box_move > built_half_skin_;
  }

  bool PackEnergy::stale_after_affine_map(const SpherePack &pack) const
  {
    // With lambda = L / L_built (per axis, smallest lambda_min) and d_i = x_i - lambda x_built,i,
    // a pair outside the list (|x_built,j - x_built,i| >= r_i + r_j + s) is now at least
    // lambda_min (r_i + r_j + s) - 2 max|d| apart: it cannot touch while
    // max|d| + max(0, 1 - lambda_min) r_max <= lambda_min s / 2. A wall (gap >= s at the
    // rebuild, walls at 0 and L) needs half as much. Under MPI every rank checks its own
    // spheres against the same bound, so the sum over two ranks holds too.
    const Eigen::Vector3d lambda = pack.box.cwiseQuotient(built_box_);
    const double lambda_min = lambda.minCoeff();
    const double largest = std::sqrt(parallel_max(pack.size(), sphere_grain, [&](std::size_t i) {
      return (pack.position[i] - lambda.cwiseProduct(built_at_[i])).squaredNorm();
    }));
    return largest + std::max(0., 1. - lambda_min) * built_max_radius_ > lambda_min * built_half_skin_;
  }

  void PackEnergy::update(const SpherePack &pack, const ContactMemoryMap &memory)
  {
    if (stale(pack)) rebuild(pack, memory);
  }

  void PackEnergy::evaluate_candidate(const SpherePack &pack, std::size_t k, bool with_energy)
  {
    const unsigned int n = pack.size();
    const Candidate &c = candidates_[k];
    Evaluation &e = evaluations_[k];
    if (c.wall) e.distance = wall_distance(pack, c.i, c.j - n, &e.normal);
    else
      {
        Eigen::Vector3d dx = pack.position[c.j] - pack.position[c.i];
        if (c.crossing) dx += pack.box.cwiseProduct(c.shift);
        e.distance = dx.norm();
        e.normal = dx / e.distance;
      }
    const double approach = c.memory.h0 - e.distance;
    e.force = e.stiffness = e.energy = 0.;
    if (approach > 0.)
      {
        const ContactState s = law_.state_from_approach(c.E_star, c.r_ij, c.memory.a0, approach);
        e.force = s.force;
        e.stiffness = s.stiffness;
        if (with_energy) e.energy = law_.elastic_energy(c.E_star, c.r_ij, c.memory.a0, approach);
      }
    force_vectors_[k] = e.force > 0. ? Eigen::Vector3d(e.force * e.normal) : Eigen::Vector3d::Zero();
    stiffnesses_[k] = e.stiffness;
  }

  void PackEnergy::evaluate(const SpherePack &pack, bool with_energy)
  {
    parallel_for(candidates_.size(), contact_grain, [&](std::size_t begin, std::size_t end) {
      for (std::size_t k = begin; k < end; ++k) evaluate_candidate(pack, k, with_energy);
    });
  }

  void PackEnergy::evaluate(const SpherePack &pack, const std::vector<unsigned int> &which, bool with_energy)
  {
    for (unsigned int k : which) evaluate_candidate(pack, k, with_energy);
  }

  double PackEnergy::energy(const SpherePack &pack, bool stress, double p_c) const
  {
    double u = 0.;
    for (const Evaluation &e : evaluations_) u += e.energy;
    if (stress) u += box_work(pack, axes_, p_c).work;
    return u;
  }

  double PackEnergy::energy_of(const std::vector<unsigned int> &which) const
  {
    double u = 0.;
    for (unsigned int k : which) u += evaluations_[k].energy;
    return u;
  }

  void PackEnergy::gradient(const SpherePack &pack, bool stress, double p_c, Eigen::VectorXd &g) const
  {
    const unsigned int n = pack.size(), L_dof = 3 * n;
    g.resize(n_dofs(pack, stress));
    // Each sphere gathers its own candidates (in parallel; candidate order within a sphere).
    parallel_for(n, sphere_grain, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) g.segment<3>(3 * i) = sphere_gradient(i);
    });
    if (!stress) return;
    g[L_dof] = 0.;
    for (unsigned int k : upper_walls_)
      if (moves_wall(candidates_[k].j - n)) g[L_dof] -= evaluations_[k].force;
    for (unsigned int k : crossing_) g[L_dof] -= force_vectors_[k].dot(candidates_[k].shift.cwiseProduct(axes_));
    g[L_dof] += box_work(pack, axes_, p_c).force;
  }

  Eigen::Vector3d PackEnergy::sphere_gradient(unsigned int i) const
  {
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    // Open candidates add +0, which leaves f bitwise unchanged; a wall's normal
    // is +-1 on its axis, so its term is the wall force on that coordinate alone.
    for (unsigned int m = incident_begin_[i]; m < incident_begin_[i + 1]; ++m)
      {
        const Incidence &r = incident_[m];
        if (r.sign > 0.) f += force_vectors_[r.candidate];
        else f -= force_vectors_[r.candidate];
      }
    return f;
  }

  void PackEnergy::incident_candidates(unsigned int i, std::vector<unsigned int> &out) const
  {
    for (unsigned int m = incident_begin_[i]; m < incident_begin_[i + 1]; ++m) out.push_back(incident_[m].candidate);
  }

  Eigen::Matrix3d PackEnergy::pair_block(const Evaluation &e, double stiffness, bool full)
  {
    const Eigen::Matrix3d nn = e.normal * e.normal.transpose();
    Eigen::Matrix3d K = stiffness * nn;
    if (full && e.force > 0.) K -= (e.force / e.distance) * (Eigen::Matrix3d::Identity() - nn);
    return K;
  }

  double PackEnergy::affine_stiffness(const Evaluation &e, const BoxAxes &axes)
  {
    // The cube's d without the factor n . n (1 to round-off), so that its bits stay.
    const double stretch = axes == all_axes() ? e.distance : e.distance * e.normal.cwiseProduct(axes).dot(e.normal);
    return e.stiffness * stretch * stretch;
  }

  void PackEnergy::build_pattern(const SpherePack &pack, bool stress)
  {
    const unsigned int n = pack.size(), n_dofs = PackEnergy::n_dofs(pack, stress), L_dof = 3 * n;
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(6 * n + 9 * candidates_.size() + 1);
    for (unsigned int i = 0; i < n; ++i)
      for (int b = 0; b < 3; ++b)
        for (int a = b; a < 3; ++a) t.emplace_back(3 * i + a, 3 * i + b, 0.);
    for (const Candidate &c : candidates_)
      {
        if (c.wall)
          {
            if (stress && moves_wall(c.j - n)) t.emplace_back(L_dof, 3 * c.i + (c.j - n) / 2, 0.);
            continue;
          }
        for (int b = 0; b < 3; ++b)
          for (int a = 0; a < 3; ++a) t.emplace_back(3 * c.j + a, 3 * c.i + b, 0.);
        if (stress && c.crossing)
          for (int a = 0; a < 3; ++a)
            {
              t.emplace_back(L_dof, 3 * c.i + a, 0.);
              t.emplace_back(L_dof, 3 * c.j + a, 0.);
            }
      }
    if (stress) t.emplace_back(L_dof, L_dof, 0.);
    hessian_.resize(n_dofs, n_dofs);
    hessian_.setFromTriplets(t.begin(), t.end());
    hessian_.makeCompressed();

    auto offset = [&](unsigned int row, unsigned int col) {
      const int *rows = hessian_.innerIndexPtr();
      const int *begin = rows + hessian_.outerIndexPtr()[col], *end = rows + hessian_.outerIndexPtr()[col + 1];
      return static_cast<int>(std::lower_bound(begin, end, static_cast<int>(row)) - rows);
    };
    diagonal_block_.resize(n);
    for (unsigned int i = 0; i < n; ++i)
      for (int b = 0; b < 3; ++b)
        for (int a = b; a < 3; ++a) diagonal_block_[i][lower_index(a, b)] = offset(3 * i + a, 3 * i + b);
    coupling_block_.assign(candidates_.size(), {});
    box_coupling_.assign(candidates_.size(), -1);
    for (std::size_t k = 0; k < candidates_.size(); ++k)
      {
        const Candidate &c = candidates_[k];
        if (c.wall)
          {
            if (stress && moves_wall(c.j - n)) box_coupling_[k] = offset(L_dof, 3 * c.i + (c.j - n) / 2);
            continue;
          }
        for (int b = 0; b < 3; ++b)
          for (int a = 0; a < 3; ++a) coupling_block_[k][3 * b + a] = offset(3 * c.j + a, 3 * c.i + b);
      }
    crossing_coupling_.assign(stress ? crossing_.size() : 0, {});
    for (std::size_t m = 0; m < crossing_coupling_.size(); ++m)
      for (int a = 0; a < 3; ++a)
        {
          crossing_coupling_[m][a] = offset(L_dof, 3 * candidates_[crossing_[m]].i + a);
          crossing_coupling_[m][3 + a] = offset(L_dof, 3 * candidates_[crossing_[m]].j + a);
        }
    box_diagonal_ = stress ? offset(L_dof, L_dof) : -1;
    hessian_version_ = pattern_version_;
    hessian_stress_ = stress;
  }

  const Eigen::SparseMatrix<double> &PackEnergy::hessian(const SpherePack &pack, bool stress, double p_c, bool full,
                                                         double incipient_gap)
  {
    if (hessian_version_ != pattern_version_ || hessian_stress_ != stress || hessian_.rows() != n_dofs(pack, stress))
      build_pattern(pack, stress);
    const unsigned int n = pack.size();
    double *v = hessian_.valuePtr();
    std::fill(v, v + hessian_.nonZeros(), 0.);
    std::size_t crossing = 0;  // the next entry of crossing_coupling_ (crossing_ ascends)
    for (std::size_t k = 0; k < candidates_.size(); ++k)
      {
        const Candidate &c = candidates_[k];
        const Evaluation &e = evaluations_[k];
        const std::array<int, 6> *L_row =
          c.crossing && crossing < crossing_coupling_.size() ? &crossing_coupling_[crossing++] : nullptr;
        double stiffness = e.stiffness;
        if (stiffness == 0. && incipient_gap > 0. && c.memory.h0 - e.distance > -incipient_gap)
          stiffness = incipient_stiffness(c);
        if (stiffness == 0. && e.force == 0.) continue;
        if (c.wall)
          {
            const unsigned int w = c.j - n, axis = w / 2;
            v[diagonal_block_[c.i][lower_index(axis, axis)]] += stiffness;
            if (box_coupling_[k] >= 0)
              {
                v[box_coupling_[k]] -= stiffness;
                v[box_diagonal_] += stiffness;
              }
            continue;
          }
        const Eigen::Matrix3d K = pair_block(e, stiffness, full);
        for (int b = 0; b < 3; ++b)
          for (int a = 0; a < 3; ++a)
            {
              if (a >= b)
                {
                  v[diagonal_block_[c.i][lower_index(a, b)]] += K(a, b);
                  v[diagonal_block_[c.j][lower_index(a, b)]] += K(a, b);
                }
              v[coupling_block_[k][3 * b + a]] -= K(a, b);
            }
        if (!L_row) continue;
        // A crossing pair's separation x_j - x_i + L s: its box row is (-K s, K s), s^T K s,
        // with s on the moved axes.
        const Eigen::Vector3d s = c.shift.cwiseProduct(axes_), Ks = K * s;
        for (int a = 0; a < 3; ++a)
          {
            v[(*L_row)[a]] -= Ks[a];
            v[(*L_row)[3 + a]] += Ks[a];
          }
        v[box_diagonal_] += s.dot(Ks);
      }
    if (stress) v[box_diagonal_] += box_work(pack, axes_, p_c).curvature;
    // A shift of 1e-9 of the largest stiffness on every unknown: rattlers stay put instead of
    // making the matrix singular; negligible for spheres in contact.
    double k_max = 0.;
    for (unsigned int c = 0; c < hessian_.cols(); ++c)
      k_max = std::max(k_max, v[hessian_.outerIndexPtr()[c]]);  // first entry of a column: its diagonal
    stiffness_scale_ = std::max(k_max, 1e-30);
    const double shift = std::max(1e-9 * k_max, 1e-30);
    for (unsigned int c = 0; c < hessian_.cols(); ++c) v[hessian_.outerIndexPtr()[c]] += shift;
    return hessian_;
  }

  double PackEnergy::incipient_stiffness(const Candidate &c) const
  {
    // The stiffness at first touch: E* a0 with a flat (dN/dDelta h = E* a, at an approach of
    // 1e-9 r_ij); nearly zero for a Hertz contact, which is also stiffness-free at touch.
    return law_.state_from_approach(c.E_star, c.r_ij, c.memory.a0, 1e-9 * c.r_ij).stiffness;
  }

  std::array<double, n_walls> PackEnergy::wall_forces() const
  {
    std::array<double, n_walls> f{};
    const unsigned int n = built_at_.size();
    for (std::size_t k = 0; k < candidates_.size(); ++k)
      if (candidates_[k].wall) f[candidates_[k].j - n] += evaluations_[k].force;
    return f;
  }

  double PackEnergy::pressure(const SpherePack &pack) const
  {
    if (!pack.cube()) return axis_stress(pack).mean();
    double sum = 0.;
    if (!pack.periodic())
      {
        for (double f : wall_forces()) sum += f;
        return sum / (6. * pack.box[0] * pack.box[0]);
      }
    for (const Evaluation &e : evaluations_) sum += e.force * e.distance;
    return sum / (3. * pack.volume());
  }

  Eigen::Vector3d PackEnergy::axis_stress(const SpherePack &pack) const
  {
    if (!pack.periodic()) return wall_stress(pack, wall_forces());
    Eigen::Vector3d sigma = Eigen::Vector3d::Zero();
    for (const Evaluation &e : evaluations_) sigma += e.force * e.distance * e.normal.cwiseProduct(e.normal);
    return sigma / pack.volume();
  }

  void PackEnergy::sphere_stiffness(std::vector<double> &k) const
  {
    const std::size_t n = built_at_.size();
    k.resize(n);
    parallel_for(n, sphere_grain, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
        {
          double sum = 0.;
          for (unsigned int m = incident_begin_[i]; m < incident_begin_[i + 1]; ++m)
            sum += stiffnesses_[incident_[m].candidate];
          k[i] = sum;
        }
    });
  }
}  // namespace pscreep::aggregate_dem
