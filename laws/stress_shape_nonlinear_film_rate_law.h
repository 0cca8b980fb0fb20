// The nonlinear-film law (nonlinear_film_rate_law.h) driven by the stress on the axis instead of
// the mean (docs/physics.md, "Rate laws"; docs/calibrated_laws.md, "A nonlinear film"): the driving
// force is s(a0/a) X, with the stress-shape factor s(x) = s_H + (1 - s_H) x^k of
// stress_shape_rate_law.h (a young, Hertz-like contact carries s_H = 3/2 of its mean stress on the
// axis, a flattened one its mean). Delta u is the dissolution on the axis, so both corrections
// apply there: the shape of the stress (young against mature contacts) and the film's
// nonlinearity (the force dependence of slow films). With a linear film this is exactly the
// eq7 stress shape law. Registered as `Rate law/Model = eq7 stress shape nonlinear film`; its
// entries are those of eq7 stress shape and the film's Disc film fraction; it fits Alpha, Beta and
// Hertz shape factor.
#pragma once

#include "nonlinear_film_rate_law.h"
#include "stress_shape_rate_law.h"

namespace pscreep::laws
{
  class StressShapeNonlinearFilmRateLaw final : public RateLaw
  {
  public:
    static constexpr const char *registered_name = "eq7 stress shape nonlinear film";

    StressShapeNonlinearFilmRateLaw(const Eq7RateLaw &eq7,
                                    double hertz_shape_factor = StressShapeRateLaw::default_hertz_shape_factor,
                                    double shape_exponent = StressShapeRateLaw::default_shape_exponent,
                                    double shape_decay_exponent = StressShapeRateLaw::default_shape_decay_exponent,
                                    double disc_film_fraction = NonlinearFilmRateLaw::default_disc_film_fraction);

    double convergence_rate_at_flat(const ContactKinetics &kinetics, double force, double radius,
                                    double flat_radius) const override;
    /// Without the flat the law is not defined: throws std::logic_error (a caller's bug).
    double convergence_rate(const ContactKinetics &kinetics, double force, double radius) const override;
    std::string description() const override;
    std::string name() const override { return registered_name; }
    PluginParameterValues parameters() const override;
    PluginParameterValues coefficients() const override { return shape.coefficients(); }

    struct Parameters : StressShapeRateLaw::Parameters
    {
      double disc_film_fraction = NonlinearFilmRateLaw::default_disc_film_fraction;
      void add_parameters(dealii::ParameterHandler &prm) override;
    };
    static std::unique_ptr<RateLaw> create(const Parameters &parameters);

    const NonlinearFilmRateLaw film;
    const StressShapeRateLaw shape;  // its coefficients and s(a0/a)
  };
}  // namespace pscreep::laws
