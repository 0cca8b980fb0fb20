#include "fire_relaxation.h"

#include "parallel.h"

#include <algorithm>
#include <cmath>

namespace pscreep
{
  namespace
  {

    double max_sphere_force(const Eigen::VectorXd &g, unsigned int n)
    {
      double m = 0.;
      for (unsigned int i = 0; i < n; ++i) m = std::max(m, g.segment<3>(3 * i).norm());
      return m;
    }

    /// Masses: the contact stiffness of each sphere, floored (spheres without contacts) by
    /// `k_floor`; for the box log-strain the stiffness of the affine mode, sum of k d^2, plus
    /// the curvature 9 p_c L^3 of the p_c L^3 term.
    void update_masses(const PackEnergy &energy, const SpherePack &pack, bool stress, double p_c, double k_floor,
                       double r_mean, std::vector<double> &mass, double &box_mass)
    {
      for (double &m : mass) m = std::max(m, k_floor);
      if (!stress) return;
      double affine = 0.;
      const auto &e = energy.evaluations();
      for (std::size_t k = 0; k < e.size(); ++k) affine += e[k].stiffness * e[k].distance * e[k].distance;
      box_mass = std::max(affine + 9. * p_c * std::pow(pack.box_side, 3),
                          k_floor * pack.size() * r_mean * r_mean);
    }
  }  // namespace

  FireReport fire_relax(PackEnergy &energy, SpherePack &pack, const ContactMemoryMap &memory, bool stress,
                        double p_c, double force_target, unsigned int max_iterations, const FireSettings &s)
  {
    const unsigned int n = pack.size();
    std::vector<Eigen::Vector3d> v(n, Eigen::Vector3d::Zero());
    double v_box = 0., dt = s.dt_start, alpha = s.alpha_start, box_mass = 1.;
    unsigned int positive = 0;
    std::vector<double> mass;
    Eigen::VectorXd g;
    FireReport report;
    // No sphere moves farther than this per iteration, nor the box by as much per grain.
    const double max_move = s.max_move * pack.min_radius(), r_mean = pack.mean_radius();
    double k_floor = 0.;
    for (unsigned int it = 0;; ++it)
      {
        energy.update(pack, memory);
        energy.evaluate(pack, false);
        energy.gradient(pack, stress, p_c, g);
        // The generalised force on eps = ln L: -(sum x_i . g_i + L dH/dL at fixed x).
        double f_box = 0.;
        if (stress)
          {
            for (unsigned int i = 0; i < n; ++i) f_box -= pack.position[i].dot(g.segment<3>(3 * i));
            f_box -= pack.box_side * g[3 * n];
          }
        report.iterations = it;
        report.max_unbalanced_force = max_sphere_force(g, n);
        report.box_force_residual = stress ? std::abs(g[3 * n]) : 0.;
        if (report.max_unbalanced_force <= force_target && report.box_force_residual <= force_target)
          {
            report.converged = true;
            return report;
          }
        if (it >= max_iterations) return report;
        // The floor of the masses follows the stiffest sphere seen, so that a sphere (or a
        // pack) whose contacts all opened does not get a vanishing mass.
        energy.sphere_stiffness(mass);
        for (double k : mass) k_floor = std::max(k_floor, s.mass_floor * k);
        if (k_floor == 0.)  // no contact yet: a contact of radius r_mean / 1000 sets the scale
          k_floor = energy.candidates().empty() ? 1. : 1e-3 * energy.candidates().front().E_star * r_mean;
        update_masses(energy, pack, stress, p_c, k_floor, r_mean, mass, box_mass);

        // Power of the forces on the current velocities: uphill means overshoot.
        double power = stress ? f_box * v_box : 0.;
        for (unsigned int i = 0; i < n; ++i) power -= g.segment<3>(3 * i).dot(v[i]);
        if (power > 0.)
          {
            if (++positive > s.delay)
              {
                dt = std::min(dt * s.dt_grow, s.dt_max);
                alpha *= s.alpha_shrink;
              }
          }
        else
          {
            // FIRE 2.0: step half back, stop, and restart cautiously.
            positive = 0;
            if (it > s.delay) dt = std::max(dt * s.dt_shrink, s.dt_min);
            alpha = s.alpha_start;
            const double back = -0.5 * dt * v_box;
            for (unsigned int i = 0; i < n; ++i) pack.position[i] = pack.position[i] * (1. + back) - 0.5 * dt * v[i];
            pack.box_side *= 1. + back;
            std::fill(v.begin(), v.end(), Eigen::Vector3d::Zero());
            v_box = 0.;
          }
        // Semi-implicit Euler in mass-scaled coordinates, then the FIRE mixing of the
        // velocity towards the force direction.
        double v2 = 0., a2 = 0.;
        for (unsigned int i = 0; i < n; ++i)
          {
            v[i] -= dt * g.segment<3>(3 * i) / mass[i];
            v2 += mass[i] * v[i].squaredNorm();
            a2 += g.segment<3>(3 * i).squaredNorm() / mass[i];
          }
        if (stress)
          {
            v_box += dt * f_box / box_mass;
            v2 += box_mass * v_box * v_box;
            a2 += f_box * f_box / box_mass;
          }
        if (power > 0. && a2 > 0.)
          {
            const double ratio = std::sqrt(v2 / a2);
            parallel_for(n, sphere_grain, [&](std::size_t b, std::size_t e) {
              for (std::size_t i = b; i < e; ++i)
                v[i] = (1. - alpha) * v[i] - alpha * ratio * g.segment<3>(3 * i) / mass[i];
            });
            v_box = (1. - alpha) * v_box + alpha * ratio * f_box / box_mass;
          }
        double largest = std::abs(dt * v_box) * 0.5 * pack.box_side / std::max(1., pack.box_side / (2. * r_mean));
        for (unsigned int i = 0; i < n; ++i) largest = std::max(largest, dt * v[i].norm());
        const double h = largest > max_move ? dt * max_move / largest : dt;
        const double strain = h * v_box;
        parallel_for(n, sphere_grain, [&](std::size_t b, std::size_t e) {
          for (std::size_t i = b; i < e; ++i) pack.position[i] = pack.position[i] * (1. + strain) + h * v[i];
        });
        pack.box_side *= 1. + strain;
      }
  }
}  // namespace pscreep
