#include "local_equilibrium.h"

#include "../common/input_error.h"

#include <algorithm>
#include <cmath>

namespace pscreep::aggregate_dem
{
  void LocalEquilibrium::select(const PackEnergy &energy, unsigned int n, const Eigen::VectorXd &g, double tolerance)
  {
    // Seeds: the largest forces (ties by index: the same set for any thread count).
    std::vector<std::pair<double, unsigned int>> forces(n);
    for (unsigned int i = 0; i < n; ++i) forces[i] = {g.segment<3>(3 * i).norm(), i};
    std::sort(forces.begin(), forces.end(), [](const auto &a, const auto &b) {
      return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    const double threshold = std::max(tolerance, settings_.seed_fraction * (n > 0 ? forces[0].first : 0.));
    local_.assign(n, -1);
    std::vector<unsigned int> front, next, incident;
    for (unsigned int k = 0; k < n && k < settings_.max_seeds && forces[k].first > threshold; ++k)
      {
        front.push_back(forces[k].second);
        local_[forces[k].second] = 0;
      }
    // Layers of neighbours through the candidates of the list (pairs only).
    const auto &candidates = energy.candidates();
    for (unsigned int layer = 0; layer < settings_.layers; ++layer)
      {
        next.clear();
        for (unsigned int i : front)
          {
            incident.clear();
            energy.incident_candidates(i, incident);
            for (unsigned int k : incident)
              {
                const PackEnergy::Candidate &c = candidates[k];
                if (c.wall) continue;
                const unsigned int other = c.i == i ? c.j : c.i;
                if (local_[other] < 0)
                  {
                    local_[other] = 0;
                    next.push_back(other);
                  }
              }
          }
        front.swap(next);
      }
    spheres_.clear();
    for (unsigned int i = 0; i < n; ++i)
      if (local_[i] >= 0)
        {
          local_[i] = static_cast<int>(spheres_.size());
          spheres_.push_back(i);
        }
  }

  void LocalEquilibrium::collect_candidates(const PackEnergy &energy)
  {
    candidates_.clear();
    for (unsigned int i : spheres_) energy.incident_candidates(i, candidates_);
    std::sort(candidates_.begin(), candidates_.end());
    candidates_.erase(std::unique(candidates_.begin(), candidates_.end()), candidates_.end());
    pattern_valid_ = false;
  }

  double LocalEquilibrium::gradient(const PackEnergy &energy, Eigen::VectorXd &g) const
  {
    g.resize(3 * spheres_.size());
    double largest = 0.;
    for (std::size_t l = 0; l < spheres_.size(); ++l)
      {
        g.segment<3>(3 * l) = energy.sphere_gradient(spheres_[l]);
        largest = std::max(largest, g.segment<3>(3 * l).norm());
      }
    return largest;
  }

  bool LocalEquilibrium::active(const PackEnergy::Evaluation &e) { return e.stiffness != 0. || e.force != 0.; }

  template <class Term>
  void LocalEquilibrium::for_each_term(const PackEnergy &energy, Term &&term) const
  {
    // The terms of the moved spheres' rows and columns of the full Hessian (lower triangle),
    // candidate by candidate: every sum of the assembly is taken in this order.
    for (unsigned int k : candidates_)
      {
        const PackEnergy::Candidate &c = energy.candidates()[k];
        const PackEnergy::Evaluation &e = energy.evaluations()[k];
        if (!active(e)) continue;
        const int li = local_[c.i];
        if (c.wall)
          {
            const int axis = static_cast<int>((c.j - n_) / 2);
            term(3 * li + axis, 3 * li + axis, e.stiffness);
            continue;
          }
        const Eigen::Matrix3d K = PackEnergy::pair_block(e, e.stiffness, true);
        const int lj = local_[c.j];
        for (int l : {li, lj})
          if (l >= 0)
            for (int b = 0; b < 3; ++b)
              for (int a = b; a < 3; ++a) term(3 * l + a, 3 * l + b, K(a, b));
        if (li >= 0 && lj >= 0)
          {
            const int row = std::max(li, lj), col = std::min(li, lj);
            for (int b = 0; b < 3; ++b)
              for (int a = 0; a < 3; ++a) term(3 * row + a, 3 * col + b, -K(a, b));
          }
      }
  }

  bool LocalEquilibrium::same_active_contacts(const PackEnergy &energy) const
  {
    if (!pattern_valid_) return false;
    for (std::size_t q = 0; q < candidates_.size(); ++q)
      if (active(energy.evaluations()[candidates_[q]]) != bool(active_[q])) return false;
    return true;
  }

  void LocalEquilibrium::build_pattern(const PackEnergy &energy)
  {
    const int m = static_cast<int>(3 * spheres_.size());
    std::vector<Eigen::Triplet<double>> t;
    for (int d = 0; d < m; ++d) t.emplace_back(d, d, 0.);  // every diagonal entry exists
    for_each_term(energy, [&](int row, int col, double) { t.emplace_back(row, col, 0.); });
    H_.resize(m, m);
    H_.setFromTriplets(t.begin(), t.end());
    H_.makeCompressed();
    slots_.clear();
    const int *outer = H_.outerIndexPtr(), *inner = H_.innerIndexPtr();
    for_each_term(energy, [&](int row, int col, double) {
      slots_.push_back(static_cast<int>(std::lower_bound(inner + outer[col], inner + outer[col + 1], row) - inner));
    });
    active_.resize(candidates_.size());
    for (std::size_t q = 0; q < candidates_.size(); ++q) active_[q] = active(energy.evaluations()[candidates_[q]]);
    pattern_valid_ = true;
  }

  const Eigen::SparseMatrix<double> &LocalEquilibrium::hessian(const PackEnergy &energy, double &scale,
                                                               bool &new_pattern)
  {
    // Assembled into the pattern of the active contacts, kept (with the solver's ordering and
    // symbolic analysis) while the same contacts are active: the same sums, in the same order,
    // as a fresh assembly from triplets.
    new_pattern = !same_active_contacts(energy);
    if (new_pattern) build_pattern(energy);
    const int m = static_cast<int>(H_.rows());
    double *v = H_.valuePtr();
    std::fill(v, v + H_.nonZeros(), 0.);
    std::size_t next = 0;
    for_each_term(energy, [&](int, int, double value) { v[slots_[next++]] += value; });
    // Lower triangle, rows ascending: the first entry of each column is its diagonal. The
    // regularisation of the full Hessian: 1e-9 of the largest stiffness on the diagonal.
    const int *first = H_.outerIndexPtr();
    double k_max = 0.;
    for (int d = 0; d < m; ++d) k_max = std::max(k_max, v[first[d]]);
    scale = std::max(k_max, 1e-30);
    for (int d = 0; d < m; ++d) v[first[d]] += std::max(1e-9 * k_max, 1e-30);
    return H_;
  }

  void LocalEquilibrium::limit(Eigen::VectorXd &step) const
  {
    double largest = 0.;
    for (std::size_t l = 0; l < spheres_.size(); ++l) largest = std::max(largest, step.segment<3>(3 * l).norm());
    if (largest > max_move_) step *= max_move_ / largest;
  }

  void LocalEquilibrium::evaluate(PackEnergy &energy, const SpherePack &pack, const ContactMemoryMap &memory)
  {
    if (energy.stale(pack))
      {
        energy.rebuild(pack, memory);
        energy.evaluate(pack, true);
        collect_candidates(energy);
      }
    else energy.evaluate(pack, candidates_, true);
  }

  bool LocalEquilibrium::line_search(PackEnergy &energy, SpherePack &pack, const ContactMemoryMap &memory,
                                     const Eigen::VectorXd &g, const Eigen::VectorXd &step, double u)
  {
    std::vector<Eigen::Vector3d> start(spheres_.size());
    for (std::size_t l = 0; l < spheres_.size(); ++l) start[l] = pack.position[spheres_[l]];
    const double slope = g.dot(step);
    const double roundoff = 1e-13 * std::abs(u) + 1e-300;
    double alpha = 1.;
    for (int ls = 0; ls < 40; ++ls, alpha *= 0.5)
      {
        for (std::size_t l = 0; l < spheres_.size(); ++l)
          pack.position[spheres_[l]] = start[l] + alpha * step.segment<3>(3 * l);
        evaluate(energy, pack, memory);
        const double trial = energy.energy_of(candidates_);
        if (trial <= u + 1e-4 * alpha * slope || std::abs(alpha * slope) < roundoff) return true;
      }
    for (std::size_t l = 0; l < spheres_.size(); ++l) pack.position[spheres_[l]] = start[l];
    evaluate(energy, pack, memory);
    return false;
  }

  LocalEquilibrium::Result LocalEquilibrium::solve(PackEnergy &energy, SpherePack &pack, const ContactMemoryMap &memory,
                                                   const Eigen::VectorXd &g, double tolerance, double max_move)
  {
    n_ = pack.size();
    max_move_ = max_move;
    select(energy, n_, g, tolerance);
    collect_candidates(energy);
    Result r;
    r.spheres = spheres_.size();
    if (spheres_.empty()) return r;
    if (!solver_) solver_ = create_linear_solver(LinearSolverParameters{"ldlt"}, 0);
    energy.evaluate(pack, candidates_, true);
    Eigen::VectorXd gl, step;
    double last_shift = 0.;
    for (unsigned int it = 0;; ++it)
      {
        r.largest_force = gradient(energy, gl);
        if (r.largest_force <= tolerance)
          {
            r.converged = true;
            return r;
          }
        if (it >= settings_.max_iterations) return r;
        ++r.iterations;
        double scale = 1.;
        bool new_pattern = true;
        const Eigen::SparseMatrix<double> &H = hessian(energy, scale, new_pattern);
        try
          {
            const double mu =
              factorize_shifted(*solver_, H, scale, new_pattern, last_shift > 1e-7 * scale ? last_shift : 0.,
                                r.factorizations, last_shift);
            last_shift = 0.1 * mu;
          }
        catch (const ConvergenceError &)
          {
            return r;
          }
        if (!solver_->solve(-gl, step)) return r;
        limit(step);
        if (!line_search(energy, pack, memory, gl, step, energy.energy_of(candidates_))) return r;
      }
  }
}  // namespace pscreep::aggregate_dem
