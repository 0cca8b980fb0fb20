#include "distributed_energy.h"

#include <deal.II/lac/dynamic_sparsity_pattern.h>

#include <algorithm>
#include <cmath>

namespace pscreep::aggregate_dem
{
  DistributedEnergy::DistributedEnergy(DistributedPack &pack, const ContactLaw &law, double skin)
      : pack_(pack), law_(law), skin_(skin * pack.mean_radius())
  {
    rebuild();
  }

  void DistributedEnergy::rebuild()
  {
    pack_.select_ghosts();
    const SpherePack &local = pack_.local();
    // PackEnergy takes its skin in mean radii of the pack it is given: the local one's differ.
    const double local_mean = local.size() > 0 ? local.mean_radius() : pack_.mean_radius();
    std::vector<std::uint64_t> after;
    energy_ = std::make_unique<PackEnergy>(law_, skin_ / local_mean);
    // Ghosts are chosen within 2 r_max + skin, the list's own reach, so the bound that keeps
    // the list valid keeps the ghosts valid too; the FIRE sums are in partner order and do not
    // depend on when the list was rebuilt.
    energy_->measure_moves_from_affine_map(true);
    energy_->rebuild(local, pack_.memory());
    for (const auto &c : energy_->candidates())  // in global indices (walls after the spheres)
      after.push_back(ContactMemoryMap::key(pack_.global_index(c.i), c.wall ? pack_.n_global() + (c.j - local.size())
                                                                            : pack_.global_index(c.j)));
    if (pack_.max(after != keys_ ? 1. : 0.) > 0.) ++pattern_version_;
    keys_.swap(after);
    classify_candidates();
  }

  void DistributedEnergy::classify_candidates()
  {
    const auto &candidates = energy_->candidates();
    const unsigned int n_owned = pack_.n_owned(), n_local = pack_.local().size();
    counted_.resize(candidates.size());
    struct Entry
    {
      std::uint64_t partner;
      Incidence incidence;
      bool counter;  // this sphere counts the candidate in the global sums
    };
    std::vector<std::vector<Entry>> per_sphere(n_owned);
    for (unsigned int k = 0; k < candidates.size(); ++k)
      {
        const auto &c = candidates[k];
        unsigned int first = c.i;
        if (!c.wall && pack_.global_index(c.j) < pack_.global_index(c.i)) first = c.j;
        counted_[k] = pack_.owned(first);
        if (c.wall)
          {
            if (pack_.owned(c.i)) per_sphere[c.i].push_back({pack_.n_global() + (c.j - n_local), {k, 1.}, true});
            continue;
          }
        if (pack_.owned(c.i)) per_sphere[c.i].push_back({pack_.global_index(c.j), {k, 1.}, first == c.i});
        if (pack_.owned(c.j)) per_sphere[c.j].push_back({pack_.global_index(c.i), {k, -1.}, first == c.j});
      }
    incident_begin_.assign(1, 0);
    incident_.clear();
    counted_lists_.clear();
    upper_wall_lists_.clear();
    crossing_lists_.clear();
    for (auto &list : per_sphere)
      {
        std::sort(list.begin(), list.end(), [](const Entry &a, const Entry &b) { return a.partner < b.partner; });
        for (const Entry &entry : list)
          {
            const unsigned int k = entry.incidence.candidate;
            incident_.push_back(entry.incidence);
            if (!entry.counter) continue;
            counted_lists_.candidates.push_back(k);
            if (candidates[k].wall && (candidates[k].j - n_local) % 2 == 1) upper_wall_lists_.candidates.push_back(k);
            if (candidates[k].crossing) crossing_lists_.candidates.push_back(k);
          }
        incident_begin_.push_back(incident_.size());
        counted_lists_.close_sphere();
        upper_wall_lists_.close_sphere();
        crossing_lists_.close_sphere();
      }
  }

  void DistributedEnergy::SphereLists::clear()
  {
    begin.assign(1, 0);
    candidates.clear();
  }

  template <typename Term>
  double DistributedEnergy::sum_over(const SphereLists &lists, const Term &term) const
  {
    std::vector<double> terms(pack_.n_owned(), 0.);
    for (unsigned int i = 0; i < pack_.n_owned(); ++i)
      for (unsigned int m = lists.begin[i]; m < lists.begin[i + 1]; ++m) terms[i] += term(lists.candidates[m]);
    return pack_.sum_over_spheres(terms);
  }

  void DistributedEnergy::update()
  {
    pack_.update_ghosts();
    if (pack_.max(energy_->stale(pack_.local()) ? 1. : 0.) > 0.) rebuild();
  }

  void DistributedEnergy::evaluate(bool with_energy) { energy_->evaluate(pack_.local(), with_energy); }

  double DistributedEnergy::energy(bool stress, double p_c) const
  {
    const auto &e = energy_->evaluations();
    double u = counted_sum([&](unsigned int k) { return e[k].energy; });
    if (stress) u += box_work(pack_.local(), axes_, p_c).work;
    return u;
  }

  void DistributedEnergy::gradient(bool stress, double p_c, Eigen::VectorXd &g) const
  {
    // Each owned sphere adds its contacts' forces in the order of the partner's global index;
    // the compact N n of each candidate, not the whole evaluation, as the loop is bound by
    // memory traffic.
    const auto &force = energy_->force_vectors();
    const unsigned int n = pack_.n_owned();
    g.resize(3 * n + (stress ? 1 : 0));
    for (unsigned int i = 0; i < n; ++i)
      {
        Eigen::Vector3d f = Eigen::Vector3d::Zero();
        for (unsigned int m = incident_begin_[i]; m < incident_begin_[i + 1]; ++m)
          {
            const Incidence &r = incident_[m];
            if (r.sign > 0.) f += force[r.candidate];
            else f -= force[r.candidate];
          }
        g.segment<3>(3 * i) = f;
      }
    if (!stress) return;
    g[3 * n] = box_derivative() + box_work(pack_.local(), axes_, p_c).force;
  }

  double DistributedEnergy::box_derivative() const
  {
    if (!pack_.local().periodic()) return -upper_wall_force();
    const auto &candidates = energy_->candidates();
    const auto &force = energy_->force_vectors();
    // N n.s has the same bits in either orientation of the pair (both vectors change sign).
    return sum_over(crossing_lists_,
                    [&](unsigned int k) { return -force[k].dot(candidates[k].shift.cwiseProduct(axes_)); });
  }

  double DistributedEnergy::upper_wall_force() const
  {
    const auto &candidates = energy_->candidates();
    const auto &e = energy_->evaluations();
    const unsigned int n_local = pack_.local().size();
    return sum_over(upper_wall_lists_,
                    [&](unsigned int k) { return moves_wall(candidates[k].j - n_local) ? e[k].force : 0.; });
  }

  double DistributedEnergy::max_sphere_force(const Eigen::VectorXd &g) const
  {
    double m = 0.;
    for (unsigned int i = 0; i < pack_.n_owned(); ++i) m = std::max(m, g.segment<3>(3 * i).squaredNorm());
    return std::sqrt(pack_.max(m));
  }

  std::array<double, n_walls> DistributedEnergy::wall_forces() const
  {
    std::array<double, n_walls> f{};
    const auto &candidates = energy_->candidates();
    const auto &e = energy_->evaluations();
    const unsigned int n_local = pack_.local().size();
    for (unsigned int w = 0; w < n_walls; ++w)
      f[w] = counted_sum(
        [&](unsigned int k) { return candidates[k].wall && candidates[k].j - n_local == w ? e[k].force : 0.; });
    return f;
  }

  double DistributedEnergy::pressure() const
  {
    if (!pack_.local().cube()) return axis_stress().mean();
    const double L = pack_.local().box[0];
    if (pack_.local().periodic())
      {
        const auto &e = energy_->evaluations();
        return counted_sum([&](unsigned int k) { return e[k].force * e[k].distance; }) / (3. * L * L * L);
      }
    double sum = 0.;
    for (double f : wall_forces()) sum += f;
    return sum / (6. * L * L);
  }

  Eigen::Vector3d DistributedEnergy::axis_stress() const
  {
    const SpherePack &p = pack_.local();
    if (!p.periodic()) return wall_stress(p, wall_forces());
    Eigen::Vector3d sigma;
    const auto &e = energy_->evaluations();
    for (int a = 0; a < 3; ++a)
      sigma[a] =
        counted_sum([&](unsigned int k) { return e[k].force * e[k].distance * e[k].normal[a] * e[k].normal[a]; }) /
        p.volume();
    return sigma;
  }

  void DistributedEnergy::build_pattern(dealii::TrilinosWrappers::SparseMatrix &H) const
  {
    const unsigned int n_dofs = 3 * pack_.n_global(), n_local = pack_.local().size();
    dealii::DynamicSparsityPattern dsp(n_dofs, n_dofs, pack_.owned_dofs());
    auto block = [&](unsigned int row_sphere, unsigned int col_sphere) {
      for (unsigned int a = 0; a < 3; ++a)
        for (unsigned int b = 0; b < 3; ++b) dsp.add(3 * row_sphere + a, 3 * col_sphere + b);
    };
    for (unsigned int i = 0; i < pack_.n_owned(); ++i) block(pack_.global_index(i), pack_.global_index(i));
    for (const auto &c : energy_->candidates())
      {
        if (c.wall || c.j >= n_local) continue;
        const unsigned int gi = pack_.global_index(c.i), gj = pack_.global_index(c.j);
        if (pack_.owned(c.i)) block(gi, gj);
        if (pack_.owned(c.j)) block(gj, gi);
      }
    H.reinit(pack_.owned_dofs(), pack_.owned_dofs(), dsp, pack_.communicator());
  }

  void DistributedEnergy::hessian(bool stress, double p_c, bool full, double shift,
                                  dealii::TrilinosWrappers::SparseMatrix &H,
                                  dealii::TrilinosWrappers::MPI::Vector &box_column, double &box_diagonal)
  {
    if (hessian_pattern_ != pattern_version_ || H.m() != 3 * pack_.n_global())
      {
        build_pattern(H);
        hessian_pattern_ = pattern_version_;
      }
    H = 0.;
    const auto &candidates = energy_->candidates();
    const auto &e = energy_->evaluations();
    const unsigned int n_owned = pack_.n_owned(), n_local = pack_.local().size();
    std::vector<Eigen::Matrix3d> diagonal(n_owned, Eigen::Matrix3d::Zero());
    std::vector<double> box(3 * n_owned, 0.);
    double k_LL = 0.;
    auto add_block = [&](unsigned int row_sphere, unsigned int col_sphere, const Eigen::Matrix3d &K) {
      for (unsigned int a = 0; a < 3; ++a)
        {
          dealii::types::global_dof_index cols[3] = {3 * col_sphere, 3 * col_sphere + 1, 3 * col_sphere + 2};
          const double values[3] = {K(a, 0), K(a, 1), K(a, 2)};
          H.add(3 * row_sphere + a, 3, cols, values);
        }
    };
    for (std::size_t k = 0; k < candidates.size(); ++k)
      {
        const auto &c = candidates[k];
        if (e[k].stiffness == 0. && e[k].force == 0.) continue;
        if (c.wall)
          {
            if (!pack_.owned(c.i)) continue;
            const unsigned int w = c.j - n_local, axis = w / 2;
            diagonal[c.i](axis, axis) += e[k].stiffness;
            if (stress && moves_wall(w))
              {
                box[3 * c.i + axis] -= e[k].stiffness;
                if (counted_[k]) k_LL += e[k].stiffness;
              }
            continue;
          }
        const Eigen::Matrix3d K = PackEnergy::pair_block(e[k], e[k].stiffness, full);
        // A pair through a face: its L row is -K s on i, +K s on j.
        const Eigen::Vector3d Ks =
          stress && c.crossing ? Eigen::Vector3d(K * c.shift.cwiseProduct(axes_)) : Eigen::Vector3d::Zero();
        if (pack_.owned(c.i))
          {
            diagonal[c.i] += K;
            add_block(pack_.global_index(c.i), pack_.global_index(c.j), -K);
            if (c.crossing)
              for (unsigned int a = 0; a < 3; ++a) box[3 * c.i + a] -= Ks[a];
          }
        if (pack_.owned(c.j))
          {
            diagonal[c.j] += K;
            add_block(pack_.global_index(c.j), pack_.global_index(c.i), -K);
            if (c.crossing)
              for (unsigned int a = 0; a < 3; ++a) box[3 * c.j + a] += Ks[a];
          }
      }
    double k_max = 0.;
    for (const auto &d : diagonal) k_max = std::max(k_max, d.diagonal().maxCoeff());
    stiffness_scale_ = std::max(pack_.max(k_max), 1e-30);
    // As in the serial Hessian: 1e-9 of the largest stiffness keeps rattlers regular.
    const double regular = std::max(1e-9 * stiffness_scale_, 1e-30) + shift;
    for (unsigned int i = 0; i < n_owned; ++i)
      add_block(pack_.global_index(i), pack_.global_index(i), diagonal[i] + regular * Eigen::Matrix3d::Identity());
    H.compress(dealii::VectorOperation::add);
    if (!stress) return;
    if (pack_.local().periodic()) k_LL = crossing_curvature(full);
    box_column.reinit(pack_.owned_dofs(), pack_.communicator());
    for (unsigned int r = 0; r < 3 * n_owned; ++r) box_column[3 * pack_.first_owned() + r] = box[r];
    box_column.compress(dealii::VectorOperation::insert);
    box_diagonal =
      (pack_.local().periodic() ? k_LL : pack_.sum(k_LL)) + box_work(pack_.local(), axes_, p_c).curvature + regular;
  }

  void DistributedEnergy::hessian_entries(bool stress, double p_c, bool full, std::vector<HessianEntry> &entries)
  {
    const auto &candidates = energy_->candidates();
    const auto &e = energy_->evaluations();
    const unsigned int n_owned = pack_.n_owned(), n_local = pack_.local().size();
    const unsigned int box_row = 3 * pack_.n_global();
    entries.clear();
    std::vector<Eigen::Matrix3d> diagonal(n_owned, Eigen::Matrix3d::Zero());
    // The L row of the pairs through a face, per owned sphere in partner order.
    std::vector<double> box_row_values(stress ? 3 * n_owned : 0, 0.);
    std::vector<char> crosses(n_owned, 0);
    // Every candidate of the list enters the pattern (open ones as zeros), as in the serial
    // Hessian: the pattern then changes only with the list.
    for (unsigned int i = 0; i < n_owned; ++i)
      {
        const unsigned int gi = pack_.global_index(i);
        for (unsigned int m = incident_begin_[i]; m < incident_begin_[i + 1]; ++m)
          {
            const unsigned int k = incident_[m].candidate;
            const auto &c = candidates[k];
            if (c.wall)
              {
                const unsigned int w = c.j - n_local, axis = w / 2;
                diagonal[i](axis, axis) += e[k].stiffness;
                if (stress && moves_wall(w)) entries.push_back({box_row, 3 * gi + axis, -e[k].stiffness});
                continue;
              }
            const Eigen::Matrix3d K = PackEnergy::pair_block(e[k], e[k].stiffness, full);
            diagonal[i] += K;
            if (stress && c.crossing)
              {
                crosses[i] = 1;
                const Eigen::Vector3d Ks = K * c.shift.cwiseProduct(axes_);
                for (unsigned int a = 0; a < 3; ++a) box_row_values[3 * i + a] -= incident_[m].sign * Ks[a];
              }
            const unsigned int gj = pack_.global_index(c.i == i ? c.j : c.i);
            if (gj < gi) continue;  // the partner's column holds it
            for (unsigned int a = 0; a < 3; ++a)
              for (unsigned int b = 0; b < 3; ++b) entries.push_back({3 * gj + b, 3 * gi + a, -K(b, a)});
          }
      }
    double k_max = 0.;
    for (const auto &d : diagonal) k_max = std::max(k_max, d.diagonal().maxCoeff());
    stiffness_scale_ = std::max(pack_.max(k_max), 1e-30);
    const double regular = std::max(1e-9 * stiffness_scale_, 1e-30);
    for (unsigned int i = 0; i < n_owned; ++i)
      {
        const unsigned int g = 3 * pack_.global_index(i);
        for (unsigned int a = 0; a < 3; ++a)
          for (unsigned int b = a; b < 3; ++b)
            entries.push_back({g + b, g + a, diagonal[i](b, a) + (a == b ? regular : 0.)});
      }
    if (!stress) return;
    double k_LL;
    if (pack_.local().periodic())
      {
        // Every sphere with a pair through a face enters the pattern, open pairs as zeros.
        for (unsigned int i = 0; i < n_owned; ++i)
          for (unsigned int a = 0; a < 3 && crosses[i]; ++a)
            entries.push_back({box_row, 3 * pack_.global_index(i) + a, box_row_values[3 * i + a]});
        k_LL = crossing_curvature(full);
      }
    else
      k_LL = sum_over(upper_wall_lists_,
                      [&](unsigned int k) { return moves_wall(candidates[k].j - n_local) ? e[k].stiffness : 0.; });
    if (pack_.rank() == 0)
      entries.push_back({box_row, box_row, k_LL + box_work(pack_.local(), axes_, p_c).curvature + regular});
  }

  double DistributedEnergy::crossing_curvature(bool full) const
  {
    const auto &candidates = energy_->candidates();
    const auto &e = energy_->evaluations();
    return sum_over(crossing_lists_, [&](unsigned int k) {
      const Eigen::Vector3d s = candidates[k].shift.cwiseProduct(axes_);
      return s.dot(PackEnergy::pair_block(e[k], e[k].stiffness, full) * s);
    });
  }

  void DistributedEnergy::sphere_stiffness(std::vector<double> &k) const
  {
    const auto &stiffness = energy_->stiffnesses();
    k.assign(pack_.n_owned(), 0.);
    for (unsigned int i = 0; i < pack_.n_owned(); ++i)
      for (unsigned int m = incident_begin_[i]; m < incident_begin_[i + 1]; ++m)
        k[i] += stiffness[incident_[m].candidate];
  }

  double DistributedEnergy::affine_stiffness() const
  {
    const auto &e = energy_->evaluations();
    return counted_sum([&](unsigned int k) { return PackEnergy::affine_stiffness(e[k], axes_); });
  }
}  // namespace pscreep::aggregate_dem
