// Eq. 7 with the film's own, nonlinear driving force (docs/physics.md, "Rate laws";
// docs/calibrated_laws.md, "A nonlinear film"). Eq. 7 is the series combination of the interface
// reaction and the film diffusion linearised in theta = ln(c/c0): both are driven by X = Omega_s
// sigma / kT. Exactly, the reaction is driven by X - theta (eq. 3) but the diffusion by the excess
// concentration c - c0 = c0 (e^theta - 1) (eq. 4 is linear in c). With one mean theta under the
// contact, the two fluxes balance when
//   (X - theta) / R_d = (e^theta - 1) / R_f,   R_d = alpha / K_s,   R_f = beta rho_s a^2 / (rho_f Z),
// and the contact converges at d(Delta u)/dt = F (X - theta) / R_d, X at the mean stress N/(pi a^2).
// For X << 1 this is eq. 7 (theta = X R_f / (R_d + R_f)); for X ~ 1-20, the stresses of young and
// loaded contacts, the film carries e^theta - 1 >> theta and a diffusion-limited contact speeds up
// with the stress far faster than linearly. R_f is eq. 7's, the Pade form of the uniformly loaded
// disc (docs/physics.md, eq. 7); with `Disc film fraction` w > 0 the film resistance is
//   R_f,eff = (1 - w) R_f + w R_disc,   R_disc = R_d (kappa I0(kappa) / (2 I1(kappa)) - 1),
// kappa^2 = 8 R_f / R_d: R_disc is the film resistance of that disc itself (R_d + R_disc in series
// give its mean rate 2 I1(kappa) / (kappa I0(kappa)) x the dissolution-controlled one), R_f to
// O(kappa^4) but growing as a, not a^2, once the film's flux leaves through a rim layer narrower
// than the contact (kappa >> 1). w = 0 (the default) is the law above bitwise. Registered as
// `Rate law/Model = eq7 nonlinear film`; its entries are eq7's (Alpha, Beta, Rate multiplier F,
// Coefficients file; Transition exponent must stay 1, the series form being the balance above)
// and Disc film fraction.
#pragma once

#include "eq7_rate_law.h"

namespace pscreep::laws
{
  class NonlinearFilmRateLaw final : public RateLaw
  {
  public:
    static constexpr const char *registered_name = "eq7 nonlinear film";

    static constexpr double default_disc_film_fraction = 0.;

    /// eq7's alpha, beta, F; its transition exponent must be 1 and w in [0, 1] (InputError otherwise).
    explicit NonlinearFilmRateLaw(const Eq7RateLaw &eq7, double disc_film_fraction = default_disc_film_fraction);

    /// theta = ln(c/c0) under the contact that balances reaction and film at the driving force X
    /// (0 <= theta <= X).
    double film_concentration_log(const ContactKinetics &kinetics, double driving_force, double radius) const;
    /// The balanced rate at the driving force X (m/s); convergence_rate takes X at the mean stress.
    double rate_at_driving_force(const ContactKinetics &kinetics, double driving_force, double radius) const;
    double convergence_rate(const ContactKinetics &kinetics, double force, double radius) const override;
    std::string description() const override;
    std::string name() const override { return registered_name; }
    /// eq7's; Disc film fraction where it is not the default (a law file of w = 0 stays as it was).
    PluginParameterValues parameters() const override;
    /// Disc film fraction appended to `p` where it is not the default (this law and its combinations).
    void append_film_values(PluginParameterValues &p) const;
    PluginParameterValues coefficients() const override { return eq7.coefficients(); }

    struct Parameters : Eq7RateLaw::Parameters
    {
      double disc_film_fraction = default_disc_film_fraction;
      void add_parameters(dealii::ParameterHandler &prm) override;
    };
    /// Declares Disc film fraction bound to `w` (section "Rate law"; this law and its combinations).
    static void declare_film_parameter(dealii::ParameterHandler &prm, double &w);
    /// A Coefficients file (laws/eq7_calibrated_file.h) must hold a law of this form.
    static std::unique_ptr<RateLaw> create(const Parameters &parameters);

    const Eq7RateLaw eq7;
    const double disc_film_fraction;

  private:
    /// R_f,eff: R_f = beta rho_s a^2 / (rho_f Z), s/m, or with w > 0 its mix with R_disc.
    double diffusion_resistance(const ContactKinetics &kinetics, double radius) const;
    /// R_f / R_d of eq. 7's two resistances (infinite without dissolution resistance).
    double resistance_ratio(const ContactKinetics &kinetics, double radius) const;
  };
}  // namespace pscreep::laws
