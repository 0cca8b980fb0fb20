#include "equilibrium.h"

#include "cell_list.h"

#include "../common/input_error.h"
#include "../common/parameters.h"

#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <cmath>
#include <sstream>

namespace pscreep
{
  void EquilibriumSettings::declare_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;
    prm.enter_subsection("Equilibrium");
    declare_entry(prm, "Force tolerance", 1e-6, Double(0.), "N",
                  "Converged when the unbalanced force on every sphere (and, under stress control, "
                  "on the box) is below this.");
    declare_entry(prm, "Maximum iterations", "1000", Integer(1), "-",
                  "Newton iterations per solve (the first loading of a just-jammed pack rearranges for hundreds).");
    declare_entry(prm, "Neighbour skin", 0.1, Double(0.), "mean radii",
                  "Verlet skin of the neighbour list; the list is rebuilt when a sphere moved half of it.");
    declare_entry(prm, "Maximum displacement per iteration", 0.25, Double(0.), "min radii",
                  "A Newton step is shortened so that no sphere (and no wall) moves farther.");
    prm.leave_subsection();
  }

  void EquilibriumSettings::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Equilibrium");
    force_tolerance = prm.get_double("Force tolerance");
    max_iterations = prm.get_integer("Maximum iterations");
    skin = prm.get_double("Neighbour skin");
    max_displacement = prm.get_double("Maximum displacement per iteration");
    prm.leave_subsection();
    require_positive("Equilibrium/Force tolerance", force_tolerance, "N");
    require_positive("Equilibrium/Neighbour skin", skin, "mean radii");
    require_positive("Equilibrium/Maximum displacement per iteration", max_displacement, "min radii");
  }

  std::string EquilibriumReport::describe() const
  {
    std::ostringstream s;
    s.precision(4);
    s << (stress_controlled ? "stress control" : "strain control") << ": " << iterations
      << " iterations, max unbalanced force " << max_unbalanced_force << " N";
    if (stress_controlled)
      s << ", box force residual " << box_force_residual << " N, p = " << pressure << " Pa (target "
        << target_pressure << " Pa, relative error " << pressure_error << ")";
    else
      s << ", p = " << pressure << " Pa";
    s << ", L = " << box_side << " m";
    return s.str();
  }

  QuasiStaticEquilibrium::QuasiStaticEquilibrium(const ContactLaw &law, const EquilibriumSettings &s)
    : law_(law), settings_(s), debug_(std::getenv("PSCREEP_DEBUG_EQUILIBRIUM") != nullptr)
  {}

  EquilibriumReport QuasiStaticEquilibrium::solve_strain_controlled(SpherePack &pack,
                                                                    const ContactMemoryMap &memory)
  {
    return solve(pack, memory, false, 0.);
  }

  EquilibriumReport QuasiStaticEquilibrium::solve_stress_controlled(SpherePack &pack,
                                                                    const ContactMemoryMap &memory,
                                                                    double p_c)
  {
    require_positive("confining pressure of a stress-controlled equilibrium", p_c, "Pa");
    return solve(pack, memory, true, p_c);
  }

  void QuasiStaticEquilibrium::setup_candidates(const SpherePack &pack, const ContactMemoryMap &memory)
  {
    const unsigned int n = pack.size();
    const double skin = settings_.skin * pack.mean_radius();
    std::vector<std::vector<unsigned int>> partners(n);
    for (const auto &p : CellList(pack, skin).close_pairs()) partners[p.first].push_back(p.second);
    std::vector<std::uint64_t> pattern;
    candidates_.clear();
    auto add = [&](unsigned int i, unsigned int j) {
      const ContactMemory *m = memory.find(i, j);
      candidates_.push_back({i, j, m ? *m : memory.new_contact(pack, i, j, law_)});
      pattern.push_back(ContactMemoryMap::key(i, j));
    };
    for (unsigned int i = 0; i < n; ++i)
      {
        for (unsigned int j : partners[i]) add(i, j);
        for (unsigned int w = 0; w < n_walls; ++w)
          if (wall_distance(pack, i, w, nullptr) < pack.radius[i] + skin) add(i, n + w);
      }
    if (pattern != pattern_) pattern_changed_ = true;  // cleared once analysed
    pattern_.swap(pattern);
    built_at_ = pack.position;
    built_box_ = pack.box_side;
  }

  bool QuasiStaticEquilibrium::candidates_stale(const SpherePack &pack) const
  {
    const double half_skin = 0.5 * settings_.skin * pack.mean_radius();
    const double box_move = std::abs(pack.box_side - built_box_);
    for (std::size_t i = 0; i < pack.size(); ++i)
      if ((pack.position[i] - built_at_[i]).norm() + box_move > half_skin) return true;
    return false;
  }

  double QuasiStaticEquilibrium::assemble(const SpherePack &pack, bool stress, double p_c,
                                          Eigen::VectorXd *g, bool full_hessian, bool with_hessian)
  {
    const unsigned int n = pack.size();
    const unsigned int L_dof = 3 * n, n_dofs = 3 * n + (stress ? 1 : 0);
    std::vector<Eigen::Triplet<double>> t;
    if (with_hessian) t.reserve(candidates_.size() * 36 + n_dofs);
    if (g) g->setZero(n_dofs);
    double energy = 0.;
    for (const Candidate &c : candidates_)
      {
        const bool wall = c.j >= n;
        Eigen::Vector3d normal;
        double d;
        if (wall)
          d = wall_distance(pack, c.i, c.j - n, &normal);
        else
          {
            const Eigen::Vector3d dx = pack.position[c.j] - pack.position[c.i];
            d = dx.norm();
            normal = dx / d;
          }
        const double E_star = wall ? law_.E_grain_wall : law_.E_grain_grain;
        const double r_ij = wall ? digby::equivalent_radius_wall(pack.radius[c.i])
                                 : digby::equivalent_radius(pack.radius[c.i], pack.radius[c.j]);
        const double approach = c.memory.h0 - d;
        double N = 0., k = 0.;
        if (approach > 0.)
          {
            const digby::ContactState s = digby::state_from_approach(E_star, r_ij, c.memory.a0, approach);
            N = s.force;
            k = s.stiffness;
            energy += digby::elastic_energy(E_star, r_ij, c.memory.a0, approach);
          }
        if (wall)
          {
            const unsigned int axis = (c.j - n) / 2, dof = 3 * c.i + axis;
            const bool upper = (c.j - n) % 2 == 1;
            if (g)
              {
                (*g)[dof] += upper ? N : -N;
                if (upper && stress) (*g)[L_dof] -= N;
              }
            if (with_hessian)
              {
                t.emplace_back(dof, dof, k);
                if (upper && stress)
                  {
                    t.emplace_back(L_dof, L_dof, k);
                    t.emplace_back(dof, L_dof, -k);
                    t.emplace_back(L_dof, dof, -k);
                  }
              }
            continue;
          }
        if (g)
          {
            g->segment<3>(3 * c.i) += N * normal;
            g->segment<3>(3 * c.j) -= N * normal;
          }
        if (with_hessian)
          {
            const Eigen::Matrix3d nn = normal * normal.transpose();
            Eigen::Matrix3d K = k * nn;
            if (full_hessian && N > 0.) K -= (N / d) * (Eigen::Matrix3d::Identity() - nn);
            for (int a = 0; a < 3; ++a)
              for (int b = 0; b < 3; ++b)
                {
                  t.emplace_back(3 * c.i + a, 3 * c.i + b, K(a, b));
                  t.emplace_back(3 * c.j + a, 3 * c.j + b, K(a, b));
                  t.emplace_back(3 * c.i + a, 3 * c.j + b, -K(a, b));
                  t.emplace_back(3 * c.j + a, 3 * c.i + b, -K(a, b));
                }
          }
      }
    if (stress)
      {
        const double L = pack.box_side;
        energy += p_c * L * L * L;
        if (g) (*g)[L_dof] += 3. * p_c * L * L;
        if (with_hessian) t.emplace_back(L_dof, L_dof, 6. * p_c * L);
      }
    if (with_hessian)
      {
        // A shift of 1e-9 of the largest contact stiffness on every unknown: rattlers stay put
        // instead of making the matrix singular; negligible for spheres in contact.
        double k_max = 0.;
        for (const auto &e : t)
          if (e.row() == e.col()) k_max = std::max(k_max, e.value());
        const double shift = std::max(1e-9 * k_max, 1e-30);
        stiffness_scale_ = std::max(k_max, 1e-30);
        for (unsigned int i = 0; i < n_dofs; ++i) t.emplace_back(i, i, shift);
        hessian_.resize(n_dofs, n_dofs);
        hessian_.setFromTriplets(t.begin(), t.end());
      }
    return energy;
  }

  bool QuasiStaticEquilibrium::newton_direction(const Eigen::VectorXd &g, Eigen::VectorXd &step,
                                                double mu)
  {
    if (pattern_changed_)
      {
        ldlt_.analyzePattern(hessian_);
        pattern_changed_ = false;
      }
    ldlt_.setShift(mu);
    ldlt_.factorize(hessian_);
    if (ldlt_.info() != Eigen::Success) return false;
    if (!(ldlt_.vectorD().array() > 0.).all()) return false;  // indefinite
    step = -ldlt_.solve(g);
    return ldlt_.info() == Eigen::Success && step.allFinite();
  }

  EquilibriumReport QuasiStaticEquilibrium::solve(SpherePack &pack, const ContactMemoryMap &memory,
                                                  bool stress, double p_c)
  {
    const unsigned int n = pack.size();
    if (stress != analyzed_stress_) pattern_.clear();  // different number of unknowns
    analyzed_stress_ = stress;
    shift_ = 0.;  // every solve starts afresh: the result depends only on the inputs (restarts)
    setup_candidates(pack, memory);
    const double max_move = settings_.max_displacement * pack.min_radius();
    EquilibriumReport report;
    report.stress_controlled = stress;
    report.target_pressure = p_c;

    Eigen::VectorXd g, step;
    auto residuals = [&](const Eigen::VectorXd &grad, double &sphere, double &box) {
      sphere = 0.;
      for (unsigned int i = 0; i < n; ++i) sphere = std::max(sphere, grad.segment<3>(3 * i).norm());
      box = stress ? std::abs(grad[3 * n]) : 0.;
    };
    auto move = [&](SpherePack &p, const SpherePack &from, const Eigen::VectorXd &dx, double alpha) {
      for (unsigned int i = 0; i < n; ++i) p.position[i] = from.position[i] + alpha * dx.segment<3>(3 * i);
      if (stress) p.box_side = from.box_side + alpha * dx[3 * n];
    };

    for (unsigned int it = 0;; ++it)
      {
        double energy = assemble(pack, stress, p_c, &g, true, true);
        residuals(g, report.max_unbalanced_force, report.box_force_residual);
        report.iterations = it;
        if (report.max_unbalanced_force <= settings_.force_tolerance &&
            report.box_force_residual <= settings_.force_tolerance)
          break;
        if (it >= settings_.max_iterations)
          {
            total_iterations_ += it;
            if (stress) report.box_side = pack.box_side;
            std::ostringstream m;
            m << "equilibrium (" << (stress ? "stress" : "strain") << " control) not reached in " << it
              << " iterations: max unbalanced force " << report.max_unbalanced_force
              << " N, box force residual " << report.box_force_residual << " N > tolerance "
              << settings_.force_tolerance
              << " N; raise 'Equilibrium/Maximum iterations', loosen 'Equilibrium/Force tolerance' "
                 "or use smaller load increments";
            throw ConvergenceError(m.str());
          }
        // Newton direction with the full Hessian; where it is indefinite, shift it by
        // mu I (mu grown tenfold until the LDL^T factorisation is positive definite: a
        // Levenberg-Marquardt / trust-region step), then remember mu/10 for the next step.
        if (!newton_direction(g, step, 0.))
          {
            ++report.shifted_steps;
            double mu = std::max(shift_, 1e-8 * stiffness_scale_);
            while (!newton_direction(g, step, mu))
              {
                mu *= 10.;
                if (mu > 1e3 * stiffness_scale_)
                  throw ConvergenceError("equilibrium: the shifted Hessian could not be factorised; "
                                         "the pack may have lost all contacts (check the pressures)");
              }
            shift_ = 0.1 * mu;
          }
        else
          shift_ *= 0.1;
        if (debug_)
          std::cerr << "  it " << it << " E " << energy << " res " << report.max_unbalanced_force << " box "
                    << report.box_force_residual << " shift " << shift_ << "\n";
        // Cap the step: no sphere moves farther than max_move relative to the affine motion
        // the box change imposes, and the box side changes by at most max_move per grain
        // across the box.
        const double dL = stress ? step[3 * n] : 0.;
        double largest = 0.;
        for (unsigned int i = 0; i < n; ++i)
          largest = std::max(largest, (step.segment<3>(3 * i) - pack.position[i] * (dL / pack.box_side)).norm());
        double scale = largest > max_move ? max_move / largest : 1.;
        const double box_cap = max_move * std::max(1., pack.box_side / (2. * pack.mean_radius()));
        if (std::abs(dL) > box_cap) scale = std::min(scale, box_cap / std::abs(dL));
        step *= scale;

        // Backtracking (Armijo) line search on the energy; near the solution the decrease
        // drops below round-off and the Newton step is taken as it is.
        const SpherePack start = pack;
        const double slope = g.dot(step);
        const double roundoff = 1e-13 * std::abs(energy) + 1e-300;
        double alpha = 1.;
        bool accepted = false;
        for (int ls = 0; ls < 40 && !accepted; ++ls, alpha *= 0.5)
          {
            move(pack, start, step, alpha);
            if (candidates_stale(pack)) setup_candidates(pack, memory);
            const double trial = assemble(pack, stress, p_c, nullptr, false, false);
            accepted = trial <= energy + 1e-4 * alpha * slope || std::abs(alpha * slope) < roundoff;
          }
        if (debug_)
          std::cerr << "    alpha " << 2. * alpha << " scale " << scale << " largest " << largest << "\n";
        if (!accepted)
          {
            total_iterations_ += it;
            pack = start;
            throw ConvergenceError("equilibrium: line search failed (no decrease of the energy along "
                                   "the Newton direction); use smaller load increments");
          }
      }
    total_iterations_ += report.iterations;

    // Wall pressures from the converged forces.
    double wall_force[n_walls] = {0., 0., 0., 0., 0., 0.};
    for (const Candidate &c : candidates_)
      if (c.j >= n)
        {
          const double d = wall_distance(pack, c.i, c.j - n, nullptr);
          const double r_ij = digby::equivalent_radius_wall(pack.radius[c.i]);
          wall_force[c.j - n] += digby::contact_force(law_.E_grain_wall, r_ij, c.memory.a0, c.memory.h0 - d);
        }
    const double area = pack.box_side * pack.box_side;
    double sum = 0.;
    for (double f : wall_force) sum += f;
    report.pressure = sum / (2. * 3. * area);
    report.box_side = pack.box_side;
    if (stress) report.pressure_error = std::abs(report.pressure - p_c) / p_c;
    return report;
  }
}  // namespace pscreep
