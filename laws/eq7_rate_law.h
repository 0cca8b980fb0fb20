// Eq. 7 of docs/physics.md: dissolution and film-diffusion resistances in series, with the
// mean stress N/(pi a^2):
//   d(Delta u)/dt = F (Omega_s/kT) (N/(pi a^2)) / [alpha/K_s + beta rho_s a^2/(rho_f Z)].
// Optional shape parameter q (`transition_exponent`, default 1 = eq. 7 exactly): the two
// resistances combine as (R_d^q + R_f^q)^(1/q), which sharpens (q > 1) or softens (q < 1)
// the transition between the dissolution- and diffusion-controlled regimes.
// Registered as `Rate law/Model = eq7` (the default).
#pragma once

#include "../common/rate_law.h"

namespace pscreep::laws
{
  class Eq7RateLaw : public RateLaw
  {
  public:
    /// The default coefficients (uniformly loaded disc, linearised: docs/physics.md).
    static constexpr double default_alpha = 1., default_beta = 0.125, default_multiplier_F = 1.,
                            default_transition_exponent = 1.;

    Eq7RateLaw(double alpha = default_alpha, double beta = default_beta, double multiplier_F = default_multiplier_F,
               double transition_exponent = default_transition_exponent);
    static constexpr const char *registered_name = "eq7";
    double convergence_rate(const ContactKinetics &kinetics, double force, double radius) const override;
    std::string description() const override;
    std::string name() const override { return registered_name; }
    /// Alpha, Beta, Rate multiplier F, Transition exponent.
    PluginParameterValues parameters() const override;
    /// Alpha, Beta (a calibration may add Transition exponent).
    PluginParameterValues coefficients() const override { return {{"Alpha", alpha}, {"Beta", beta}}; }

    /// Dissolution-controlled limit F K_s X / alpha (Z -> infinity), m/s.
    double dissolution_controlled_rate(const ContactKinetics &k, double force, double radius) const;
    /// Diffusion-controlled limit F rho_f Z X / (beta rho_s a^2) (K_s -> infinity), m/s.
    double diffusion_controlled_rate(const ContactKinetics &k, double force, double radius) const;
    bool has_default_coefficients() const;

    /// The law of a calibrated law file (laws/eq7_calibrated_file.h) with its validity ranges;
    /// errors name `parameter`.
    static Eq7RateLaw from_calibrated_file(const std::string &path, const std::string &parameter,
                                           double multiplier_F = default_multiplier_F);

    /// Alpha, Beta, Rate multiplier F, Transition exponent, Coefficients file (section "Rate
    /// law"), bound to the members.
    struct Parameters : LawParameters
    {
      double alpha = default_alpha, beta = default_beta, multiplier_F = default_multiplier_F,
             transition_exponent = default_transition_exponent;
      std::string coefficients_file;
      void add_parameters(dealii::ParameterHandler &prm) override;
    };
    /// A coefficients file (laws/eq7_calibrated_file.h) overrides Alpha, Beta and q and sets
    /// the validity ranges.
    static std::unique_ptr<RateLaw> create(const Parameters &parameters);

    double alpha, beta, multiplier_F, transition_exponent;
  };
}  // namespace pscreep::laws
