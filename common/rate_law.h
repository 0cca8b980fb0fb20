// The one-contact creep law: the rate at which two grain centres converge by dissolution,
// d(Delta u)/dt, as a function of the contact force and the stressed contact radius.
// The DEM and the chain depend only on this interface; a new law is one new class.
#pragma once

#include "material.h"

#include <memory>
#include <string>
#include <vector>

namespace dealii { class ParameterHandler; }

namespace pscreep
{
  class RateLaw
  {
  public:
    virtual ~RateLaw() = default;
    /// d(Delta u)/dt in m/s of a contact carrying the (effective) normal force N (N) over the
    /// stressed radius a (m), with the kinetics of its temperature and film.
    virtual double convergence_rate(const ContactKinetics &kinetics, double force,
                                    double radius) const = 0;
    /// One line describing the law and its coefficients (written to the outputs).
    virtual std::string description() const = 0;
  };

  /// Where a calibrated law was fitted (ranges of the FEM cases); empty = no limits known.
  struct ValidityRanges
  {
    bool known = false;
    double temperature[2] = {0., 0.};       // K
    double film_retardation[2] = {0., 0.};  // -
    double grain_radius[2] = {0., 0.};      // m (radius R of the FEM grain)
    double contact_radius[2] = {0., 0.};    // a, m
    double mean_stress[2] = {0., 0.};       // N/(pi a^2), Pa
  };

  /// Eq. 7: dissolution and film-diffusion resistances in series, with the mean stress
  /// N/(pi a^2):
  ///   d(Delta u)/dt = F (Omega_s/kT) (N/(pi a^2)) / [alpha/K_s + beta rho_s a^2/(rho_f Z)].
  /// Optional shape parameter q (`transition_exponent`, default 1 = eq. 7 exactly): the two
  /// resistances combine as (R_d^q + R_f^q)^(1/q), which sharpens (q > 1) or softens (q < 1)
  /// the transition between the dissolution- and diffusion-controlled regimes.
  class Eq7RateLaw : public RateLaw
  {
  public:
    Eq7RateLaw(double alpha = 1., double beta = 1. / 8., double multiplier_F = 1.,
               double transition_exponent = 1.);
    double convergence_rate(const ContactKinetics &kinetics, double force,
                            double radius) const override;
    std::string description() const override;

    /// Dissolution-controlled limit F K_s X / alpha (Z -> infinity), m/s.
    double dissolution_controlled_rate(const ContactKinetics &k, double force, double radius) const;
    /// Diffusion-controlled limit F rho_f Z X / (beta rho_s a^2) (K_s -> infinity), m/s.
    double diffusion_controlled_rate(const ContactKinetics &k, double force, double radius) const;

    /// Conditions (T, f_r, grain radius) outside the validity ranges, as readable text
    /// (empty if inside or if no ranges are known).
    std::vector<std::string> conditions_outside_validity(double T, double fr, double grain_radius) const;
    /// Whether a contact state (a, N) lies outside the ranges of contact radius and mean stress.
    bool contact_outside_validity(double force, double radius) const;

    double alpha, beta, multiplier_F, transition_exponent;
    std::string source = "default coefficients";  // or the coefficients file it came from
    ValidityRanges validity;
    /// What to do when a run's conditions leave the validity ranges ("warn" or "refuse").
    std::string validity_policy = "warn";
  };

  /// Checks a run's conditions against the law's validity ranges: with policy "refuse" an
  /// InputError, with "warn" one warning line per violation on stderr. Returns the violations
  /// (for the run's summary).
  std::vector<std::string> check_rate_law_validity(const Eq7RateLaw &law, double T, double fr,
                                                   double grain_radius);

  /// Section "Rate law" of an input file: Alpha, Beta, Rate multiplier F, Coefficients file.
  void declare_rate_law_parameters(dealii::ParameterHandler &prm);
  /// Builds the law the parameters ask for (a coefficients file overrides Alpha and Beta).
  std::unique_ptr<Eq7RateLaw> create_rate_law(dealii::ParameterHandler &prm);
}  // namespace pscreep
