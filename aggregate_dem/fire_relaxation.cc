#include "fire_relaxation.h"

#include "parallel.h"

#include <algorithm>
#include <cmath>

namespace pscreep
{
  namespace
  {

    /// The largest |g_i|: the root of the largest square, the same number as the largest root.
    double max_sphere_force(const Eigen::VectorXd &g, unsigned int n)
    {
      return std::sqrt(
        parallel_max(n, sphere_grain, [&](std::size_t i) { return g.segment<3>(3 * i).squaredNorm(); }));
    }

    /// terms[i] = term(i) for i < n, in parallel (the sums over them are then taken in order).
    template <typename Term>
    void form_terms(std::size_t n, std::size_t grain, std::vector<double> &terms, const Term &term)
    {
      terms.resize(n);
      parallel_for(n, grain, [&](std::size_t b, std::size_t e) {
        for (std::size_t i = b; i < e; ++i) terms[i] = term(i);
      });
    }

    /// Masses: the contact stiffness of each sphere, floored (spheres without contacts) by
    /// `k_floor`; for the box log-strain the stiffness of the affine mode, sum of k d^2, plus
    /// the curvature 9 p_c L^3 of the p_c L^3 term.
    void update_masses(const PackEnergy &energy, const SpherePack &pack, bool stress, double p_c, double k_floor,
                       double r_mean, std::vector<double> &mass, double &box_mass, std::vector<double> &terms)
    {
      parallel_for(mass.size(), sphere_grain, [&](std::size_t b, std::size_t e) {
        for (std::size_t i = b; i < e; ++i) mass[i] = std::max(mass[i], k_floor);
      });
      if (!stress) return;
      const auto &e = energy.evaluations();
      form_terms(e.size(), contact_grain, terms,
                 [&](std::size_t k) { return e[k].stiffness * e[k].distance * e[k].distance; });
      const double affine = ordered_sum(0., terms);
      box_mass = std::max(affine + 9. * p_c * std::pow(pack.box_side, 3),
                          k_floor * pack.size() * r_mean * r_mean);
    }

    /// One FIRE 2.0 relaxation in mass-scaled coordinates: the spheres, and under stress
    /// control the box log-strain eps = ln L as one more degree of freedom.
    class FireRelaxation
    {
    public:
      FireRelaxation(PackEnergy &energy, SpherePack &pack, const ContactMemoryMap &memory, bool stress, double p_c,
                     const FireSettings &s)
        : energy_(energy), pack_(pack), memory_(memory), stress_(stress), p_c_(p_c), s_(s), n_(pack.size()),
          v_(n_, Eigen::Vector3d::Zero()), dt_(s.dt_start), alpha_(s.alpha_start),
          // No sphere moves farther than this per iteration, nor the box by as much per grain.
          max_move_(s.max_move * pack.min_radius()), r_mean_(pack.mean_radius())
      {}

      /// The energy gradient g at the current state; returns the generalised force on
      /// eps = ln L: -(sum x_i . g_i + L dH/dL at fixed x).
      double evaluate_forces()
      {
        energy_.update(pack_, memory_);
        energy_.evaluate(pack_, false);
        energy_.gradient(pack_, stress_, p_c_, g_);
        if (!stress_) return 0.;
        form_terms(n_, sphere_grain, terms_,
                   [&](std::size_t i) { return -pack_.position[i].dot(g_.segment<3>(3 * i)); });
        return ordered_sum(0., terms_) - pack_.box_side * g_[3 * n_];
      }

      void report_forces(FireReport &report) const
      {
        report.max_unbalanced_force = max_sphere_force(g_, n_);
        report.box_force_residual = stress_ ? std::abs(g_[3 * n_]) : 0.;
      }

      /// The floor of the masses follows the stiffest sphere seen, so that a sphere (or a pack)
      /// whose contacts all opened does not get a vanishing mass.
      void update_masses()
      {
        energy_.sphere_stiffness(mass_);
        const double k_max = parallel_max(n_, sphere_grain, [&](std::size_t i) { return mass_[i]; });
        k_floor_ = std::max(k_floor_, s_.mass_floor * k_max);
        if (k_floor_ == 0.)  // no contact yet: a contact of radius r_mean / 1000 sets the scale
          k_floor_ = energy_.candidates().empty() ? 1. : 1e-3 * energy_.candidates().front().E_star * r_mean_;
        pscreep::update_masses(energy_, pack_, stress_, p_c_, k_floor_, r_mean_, mass_, box_mass_, terms_);
      }

      /// Power of the forces on the current velocities: uphill means overshoot.
      double power(double f_box)
      {
        form_terms(n_, sphere_grain, terms_, [&](std::size_t i) { return -g_.segment<3>(3 * i).dot(v_[i]); });
        return ordered_sum(stress_ ? f_box * v_box_ : 0., terms_);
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
        parallel_for(n_, sphere_grain, [&](std::size_t b, std::size_t e) {
          for (std::size_t i = b; i < e; ++i) pack_.position[i] = pack_.position[i] * (1. + back) - 0.5 * dt_ * v_[i];
        });
        pack_.box_side *= 1. + back;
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
        double v2 = ordered_sum(0., terms_), a2 = ordered_sum(0., a2_terms_);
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
        double largest = std::abs(dt_ * v_box_) * 0.5 * pack_.box_side / std::max(1., pack_.box_side / (2. * r_mean_));
        // The root of the largest square: the same number as the largest root.
        const double v2_max = parallel_max(n_, sphere_grain, [&](std::size_t i) { return v_[i].squaredNorm(); });
        largest = std::max(largest, dt_ * std::sqrt(v2_max));
        const double h = largest > max_move_ ? dt_ * max_move_ / largest : dt_;
        const double strain = h * v_box_;
        parallel_for(n_, sphere_grain, [&](std::size_t b, std::size_t e) {
          for (std::size_t i = b; i < e; ++i) pack_.position[i] = pack_.position[i] * (1. + strain) + h * v_[i];
        });
        pack_.box_side *= 1. + strain;
      }

    private:
      PackEnergy &energy_;
      SpherePack &pack_;
      const ContactMemoryMap &memory_;
      const bool stress_;
      const double p_c_;
      const FireSettings &s_;
      const unsigned int n_;
      std::vector<Eigen::Vector3d> v_;
      double v_box_ = 0., dt_, alpha_, box_mass_ = 1.;
      unsigned int positive_ = 0;
      std::vector<double> mass_;
      std::vector<double> terms_, a2_terms_;  // per-item terms of the sums, formed in parallel
      Eigen::VectorXd g_;
      const double max_move_, r_mean_;
      double k_floor_ = 0.;
    };
  }  // namespace

  FireReport fire_relax(PackEnergy &energy, SpherePack &pack, const ContactMemoryMap &memory, bool stress,
                        double p_c, double force_target, unsigned int max_iterations, const FireSettings &s)
  {
    FireRelaxation fire(energy, pack, memory, stress, p_c, s);
    FireReport report;
    for (unsigned int it = 0;; ++it)
      {
        const double f_box = fire.evaluate_forces();
        report.iterations = it;
        fire.report_forces(report);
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
}  // namespace pscreep
