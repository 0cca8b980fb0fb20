// The FIRE 2.0 dynamics of fire_relaxation.h, written once for any "system" that supplies the
// spheres it moves and the sums over the whole pack: the serial pack (fire_relaxation.cc) and
// the pack spread over MPI ranks (distributed/distributed_equilibrium.cc). A System provides
//   unsigned int n() const;                    the spheres this process moves
//   std::vector<Eigen::Vector3d> &positions(); their centres (at least n() of them)
//   const BoxAxes &box_axes() const;          the box lengths the box unknown moves
//   double box_coordinate() const;             their common length c
//   void scale_box(double f);                  c times f
//   double volume() const;                     of the box
//   void evaluate(Eigen::VectorXd &g);         g = dU/dx of the n() spheres (+ the box entry)
//   void sphere_stiffness(std::vector<double> &k); per moved sphere
//   double sum(double first, const std::vector<double> &terms) const;  over the whole pack
//   double max(double local) const;            over the whole pack
//   double affine_stiffness();                 sum of k d^2 over the pack's contacts
//   double first_contact_stiffness() const;    a stiffness scale for a pack without contacts
//   double n_total(), r_mean(), r_min() const; of the whole pack
#pragma once

#include "fire_relaxation.h"
#include "parallel.h"

#include "../common/progress.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace pscreep::aggregate_dem
{
  namespace fire
  {
    /// terms[i] = term(i) for i < n, in parallel (the sums over them are then taken in order).
    template <typename Term>
    void form_terms(std::size_t n, std::size_t grain, std::vector<double> &terms, const Term &term)
    {
      terms.resize(n);
      parallel_for(n, grain, [&](std::size_t b, std::size_t e) {
        for (std::size_t i = b; i < e; ++i) terms[i] = term(i);
      });
    }

    /// One FIRE 2.0 relaxation in mass-scaled coordinates: the spheres, and under stress
    /// control the box log-strain eps = ln c as one more degree of freedom (an affine strain
    /// of the moved axes).
    template <class System>
    class Dynamics
    {
    public:
      Dynamics(System &system, bool stress, double p_c, const FireParameters &s)
          : sys_(system), stress_(stress), p_c_(p_c), s_(s), n_(system.n()), v_(n_, Eigen::Vector3d::Zero()),
            dt_(s.dt_start), alpha_(s.alpha_start),
            // No sphere moves farther than this per iteration, nor the box by as much per grain.
            max_move_(s.max_move * system.r_min()), r_mean_(system.r_mean()), axes_(system.box_axes())
      {
      }

      /// The energy gradient g at the current state; returns the generalised force on
      /// eps = ln c: -(sum x_i . g_i over the moved axes + c dH/dc at fixed x).
      double evaluate_forces()
      {
        sys_.evaluate(g_);
        if (!stress_) return 0.;
        const auto &x = sys_.positions();
        form_terms(n_, sphere_grain, terms_,
                   [&](std::size_t i) { return -x[i].cwiseProduct(axes_).dot(g_.segment<3>(3 * i)); });
        return sys_.sum(0., terms_) - sys_.box_coordinate() * g_[3 * n_];
      }

      void report_forces(FireReport &report) const
      {
        // The root of the largest square: the same number as the largest root.
        report.max_unbalanced_force = std::sqrt(
          sys_.max(parallel_max(n_, sphere_grain, [&](std::size_t i) { return g_.segment<3>(3 * i).squaredNorm(); })));
        report.box_force_residual = stress_ ? std::abs(g_[3 * n_]) : 0.;
      }

      /// Masses: the contact stiffness of each sphere, floored by a floor that follows the
      /// stiffest sphere seen (a sphere whose contacts all opened keeps a mass); for the box
      /// log-strain the stiffness of the affine mode, sum of k d^2 (of the moved axes), plus
      /// the curvature m^2 sigma V of the sigma V term (m moved axes; 9 p_c L^3 for the cube).
      void update_masses()
      {
        sys_.sphere_stiffness(mass_);
        const double k_max = sys_.max(parallel_max(n_, sphere_grain, [&](std::size_t i) { return mass_[i]; }));
        k_floor_ = std::max(k_floor_, s_.mass_floor * k_max);
        if (k_floor_ == 0.)  // no contact yet: a contact of radius r_mean / 1000 sets the scale
          k_floor_ = sys_.first_contact_stiffness();
        parallel_for(mass_.size(), sphere_grain, [&](std::size_t b, std::size_t e) {
          for (std::size_t i = b; i < e; ++i) mass_[i] = std::max(mass_[i], k_floor_);
        });
        if (!stress_) return;
        const double m = axes_.sum();
        box_mass_ = std::max(sys_.affine_stiffness() + m * m * p_c_ * sys_.volume(),
                             k_floor_ * sys_.n_total() * r_mean_ * r_mean_);
      }

      /// Power of the forces on the current velocities: uphill means overshoot.
      double power(double f_box)
      {
        form_terms(n_, sphere_grain, terms_, [&](std::size_t i) { return -g_.segment<3>(3 * i).dot(v_[i]); });
        return sys_.sum(stress_ ? f_box * v_box_ : 0., terms_);
      }

      /// Downhill long enough: longer steps, less mixing. Uphill (FIRE 2.0): step half back,
      /// stop, and restart cautiously.
      void adapt_time_step(double power, unsigned int it)
      {
        if (power > 0.)
          {
            if (++positive_ > s_.delay)
              {
                dt_ = std::min(dt_ * s_.dt_grow, s_.dt_max);
                alpha_ *= s_.alpha_shrink;
              }
            return;
          }
        positive_ = 0;
        if (it > s_.delay) dt_ = std::max(dt_ * s_.dt_shrink, s_.dt_min);
        alpha_ = s_.alpha_start;
        const double back = -0.5 * dt_ * v_box_;
        const Eigen::Vector3d f = Eigen::Vector3d::Ones() + back * axes_;
        auto &x = sys_.positions();
        parallel_for(n_, sphere_grain, [&](std::size_t b, std::size_t e) {
          for (std::size_t i = b; i < e; ++i) x[i] = x[i].cwiseProduct(f) - 0.5 * dt_ * v_[i];
        });
        sys_.scale_box(1. + back);
        std::fill(v_.begin(), v_.end(), Eigen::Vector3d::Zero());
        v_box_ = 0.;
      }

      /// Semi-implicit Euler in mass-scaled coordinates, then the FIRE mixing of the velocity
      /// towards the force direction.
      void accelerate(double power, double f_box)
      {
        terms_.resize(n_);
        a2_terms_.resize(n_);
        parallel_for(n_, sphere_grain, [&](std::size_t b, std::size_t e) {
          for (std::size_t i = b; i < e; ++i)
            {
              v_[i] -= dt_ * g_.segment<3>(3 * i) / mass_[i];
              terms_[i] = mass_[i] * v_[i].squaredNorm();
              a2_terms_[i] = g_.segment<3>(3 * i).squaredNorm() / mass_[i];
            }
        });
        double v2 = sys_.sum(0., terms_), a2 = sys_.sum(0., a2_terms_);
        if (stress_)
          {
            v_box_ += dt_ * f_box / box_mass_;
            v2 += box_mass_ * v_box_ * v_box_;
            a2 += f_box * f_box / box_mass_;
          }
        if (power > 0. && a2 > 0.)
          {
            const double ratio = std::sqrt(v2 / a2);
            parallel_for(n_, sphere_grain, [&](std::size_t b, std::size_t e) {
              for (std::size_t i = b; i < e; ++i)
                v_[i] = (1. - alpha_) * v_[i] - alpha_ * ratio * g_.segment<3>(3 * i) / mass_[i];
            });
            v_box_ = (1. - alpha_) * v_box_ + alpha_ * ratio * f_box / box_mass_;
          }
      }

      /// Moves the spheres and the box by the velocities, the step shortened so that nothing
      /// moves farther than the largest move.
      void move()
      {
        const double L = sys_.box_coordinate();
        double largest = std::abs(dt_ * v_box_) * 0.5 * L / std::max(1., L / (2. * r_mean_));
        // The root of the largest square: the same number as the largest root.
        const double v2_max =
          sys_.max(parallel_max(n_, sphere_grain, [&](std::size_t i) { return v_[i].squaredNorm(); }));
        largest = std::max(largest, dt_ * std::sqrt(v2_max));
        const double h = largest > max_move_ ? dt_ * max_move_ / largest : dt_;
        const double strain = h * v_box_;
        const Eigen::Vector3d f = Eigen::Vector3d::Ones() + strain * axes_;
        auto &x = sys_.positions();
        parallel_for(n_, sphere_grain, [&](std::size_t b, std::size_t e) {
          for (std::size_t i = b; i < e; ++i) x[i] = x[i].cwiseProduct(f) + h * v_[i];
        });
        sys_.scale_box(1. + strain);
      }

    private:
      System &sys_;
      const bool stress_;
      const double p_c_;
      const FireParameters &s_;
      const unsigned int n_;
      std::vector<Eigen::Vector3d> v_;
      double v_box_ = 0., dt_, alpha_, box_mass_ = 1.;
      unsigned int positive_ = 0;
      std::vector<double> mass_;
      std::vector<double> terms_, a2_terms_;  // per-item terms of the sums, formed in parallel
      Eigen::VectorXd g_;
      const double max_move_, r_mean_;
      const BoxAxes axes_;
      double k_floor_ = 0.;
    };

    /// The FIRE loop: until the unbalanced force of every sphere and of the box is below
    /// `force_target`, or `max_iterations` are spent; its residuals go to `progress`, if any.
    template <class System>
    FireReport relax(System &system, bool stress, double p_c, double force_target, unsigned int max_iterations,
                     const FireParameters &s, SolveProgress *progress = nullptr)
    {
      Dynamics<System> fire(system, stress, p_c, s);
      FireReport report;
      for (unsigned int it = 0;; ++it)
        {
          const double f_box = fire.evaluate_forces();
          report.iterations = it;
          fire.report_forces(report);
          if (progress)
            progress->iteration("FIRE", it, report.max_unbalanced_force, report.box_force_residual, force_target);
          if (report.max_unbalanced_force <= force_target && report.box_force_residual <= force_target)
            {
              report.converged = true;
              return report;
            }
          if (it >= max_iterations) return report;
          fire.update_masses();
          const double power = fire.power(f_box);
          fire.adapt_time_step(power, it);
          fire.accelerate(power, f_box);
          fire.move();
        }
    }
  }  // namespace fire
}  // namespace pscreep::aggregate_dem
