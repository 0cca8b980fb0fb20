// Eq. 7 with a stress-shape factor that depends on the flat a0 of the stressed radius a
// (docs/physics.md, "Rate laws"; docs/calibrated_laws.md, "A stress-shape factor"):
//   d(Delta u)/dt = s(a0/a) x eq. 7,   s(x) = s_H + (1 - s_H) x^k.
// Delta u is the dissolution on the axis. Eq. 7 takes the stress of the contact as uniform, at
// its mean N/(pi a^2); a young (Hertz-like, a0 << a) contact carries s_H = 3/2 of the mean on
// the axis, where a flattened one (a0 -> a), whose stress the dissolution has made nearly
// uniform over the flat, carries the mean: s(0) = s_H, s(1) = 1. k (Shape exponent, default 2):
// how fast the flat takes over, (a0/a)^2 being the share of the stressed disc that the flat
// covers. m (Shape decay exponent, default 1: the form above) generalises it to
//   s(x) = 1 + (s_H - 1) (1 - x^k)^m,
// how the excess over the mean decays as the flat takes over: the factor the contact FEM asks for
// falls faster than 1 - x^2 at first and reaches 1 smoothly, with zero slope, before the flat
// covers the disc (k = 2, m = 3: docs/calibrated_laws.md, "A nonlinear film"). s_H (Hertz shape
// factor) is the one coefficient the calibration fits with alpha and beta. Registered as
// `Rate law/Model = eq7 stress shape`; Alpha, Beta, Rate multiplier F, Transition exponent and
// Coefficients file are eq7's entries (shared).
#pragma once

#include "eq7_rate_law.h"

namespace pscreep::laws
{
  class StressShapeRateLaw final : public RateLaw
  {
  public:
    static constexpr const char *registered_name = "eq7 stress shape";
    static constexpr double default_hertz_shape_factor = 1.5, default_shape_exponent = 2.,
                            default_shape_decay_exponent = 1.;

    /// s_H > 0, k > 0 and m > 0; throws InputError otherwise.
    StressShapeRateLaw(const Eq7RateLaw &eq7, double hertz_shape_factor = default_hertz_shape_factor,
                       double shape_exponent = default_shape_exponent,
                       double shape_decay_exponent = default_shape_decay_exponent);

    /// The factor s(a0/a) (a0/a clamped to [0, 1]); with m = 1 s_H + (1 - s_H) x^k as written.
    double shape_factor(double flat_radius, double radius) const;
    /// "s_H + (1 - s_H)(a0/a)^k" (m = 1) or "1 + (s_H - 1)(1 - (a0/a)^k)^m", for descriptions.
    std::string shape_formula() const;
    /// ", s_H = ..., k = ...[, m = ...]" (10 digits), for descriptions.
    std::string shape_values() const;
    double convergence_rate_at_flat(const ContactKinetics &kinetics, double force, double radius,
                                    double flat_radius) const override;
    /// Without the flat the law is not defined: throws std::logic_error (a caller's bug).
    double convergence_rate(const ContactKinetics &kinetics, double force, double radius) const override;
    std::string description() const override;
    std::string name() const override { return registered_name; }
    PluginParameterValues parameters() const override;
    PluginParameterValues coefficients() const override;

    /// eq7's entries, then Hertz shape factor, Shape exponent and Shape decay exponent (section
    /// "Rate law").
    struct Parameters : Eq7RateLaw::Parameters
    {
      double hertz_shape_factor = default_hertz_shape_factor, shape_exponent = default_shape_exponent,
             shape_decay_exponent = default_shape_decay_exponent;
      void add_parameters(dealii::ParameterHandler &prm) override;
    };
    /// A Coefficients file (laws/eq7_calibrated_file.h) must hold a law of this form; it replaces
    /// every coefficient but F and sets the validity ranges and the flat geometry.
    static std::unique_ptr<RateLaw> create(const Parameters &parameters);

    const Eq7RateLaw eq7;
    const double hertz_shape_factor, shape_exponent, shape_decay_exponent;
  };
}  // namespace pscreep::laws
