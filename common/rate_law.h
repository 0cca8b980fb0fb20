// The one-contact creep law: the rate at which two grain centres converge by dissolution,
// d(Delta u)/dt, as a function of the contact force and the stressed contact radius.
// The DEM and the chain depend only on this interface; a new law is one new class.
#pragma once

#include "material.h"

#include <memory>
#include <string>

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

  /// Eq. 7: dissolution and film-diffusion resistances in series, with the mean stress
  /// N/(pi a^2):
  ///   d(Delta u)/dt = F (Omega_s/kT) (N/(pi a^2)) / [alpha/K_s + beta rho_s a^2/(rho_f Z)].
  class Eq7RateLaw : public RateLaw
  {
  public:
    Eq7RateLaw(double alpha = 1., double beta = 1. / 8., double multiplier_F = 1.);
    double convergence_rate(const ContactKinetics &kinetics, double force,
                            double radius) const override;
    std::string description() const override;

    /// Dissolution-controlled limit F K_s X / alpha (Z -> infinity), m/s.
    double dissolution_controlled_rate(const ContactKinetics &k, double force, double radius) const;
    /// Diffusion-controlled limit F rho_f Z X / (beta rho_s a^2) (K_s -> infinity), m/s.
    double diffusion_controlled_rate(const ContactKinetics &k, double force, double radius) const;

    double alpha, beta, multiplier_F;
    std::string source = "default coefficients";  // or the coefficients file it came from
  };

  /// Section "Rate law" of an input file: Alpha, Beta, Rate multiplier F, Coefficients file.
  void declare_rate_law_parameters(dealii::ParameterHandler &prm);
  /// Builds the law the parameters ask for (a coefficients file overrides Alpha and Beta).
  std::unique_ptr<Eq7RateLaw> create_rate_law(dealii::ParameterHandler &prm);
}  // namespace pscreep
