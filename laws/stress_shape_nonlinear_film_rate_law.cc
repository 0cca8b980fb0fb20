#include "stress_shape_nonlinear_film_rate_law.h"

#include "eq7_calibrated_file.h"

#include <sstream>
#include <stdexcept>

namespace pscreep::laws
{
  StressShapeNonlinearFilmRateLaw::StressShapeNonlinearFilmRateLaw(const Eq7RateLaw &eq7, double s_H, double k,
                                                                   double m, double w)
      : film(eq7, w), shape(eq7, s_H, k, m)
  {
    source = eq7.source;
  }

  double StressShapeNonlinearFilmRateLaw::convergence_rate_at_flat(const ContactKinetics &k, double force,
                                                                   double radius, double flat_radius) const
  {
    if (force <= 0. || radius <= 0.) return 0.;
    const double X_mean = k.stress_to_driving_force() * force / (pi * radius * radius);
    return film.rate_at_driving_force(k, shape.shape_factor(flat_radius, radius) * X_mean, radius);
  }

  double StressShapeNonlinearFilmRateLaw::convergence_rate(const ContactKinetics &, double, double) const
  {
    throw std::logic_error(
      "the eq7 stress shape nonlinear film law needs the flat radius: call convergence_rate_at_flat");
  }

  std::string StressShapeNonlinearFilmRateLaw::description() const
  {
    std::ostringstream s;
    s.precision(10);
    s << "eq. 7 with the nonlinear film at the axis driving force s(a0/a) X, s = " << shape.shape_formula()
      << ": alpha = " << film.eq7.alpha << ", beta = " << film.eq7.beta << ", F = " << film.eq7.multiplier_F
      << shape.shape_values();
    if (film.disc_film_fraction != 0.) s << ", disc film w = " << film.disc_film_fraction;
    s << " (" << source << ")";
    return s.str();
  }

  PluginParameterValues StressShapeNonlinearFilmRateLaw::parameters() const
  {
    PluginParameterValues p = shape.parameters();
    film.append_film_values(p);
    return p;
  }

  void StressShapeNonlinearFilmRateLaw::Parameters::add_parameters(dealii::ParameterHandler &prm)
  {
    StressShapeRateLaw::Parameters::add_parameters(prm);
    NonlinearFilmRateLaw::declare_film_parameter(prm, disc_film_fraction);
  }

  std::unique_ptr<RateLaw> StressShapeNonlinearFilmRateLaw::create(const Parameters &p)
  {
    return create_eq7_form(p, registered_name, [&](const Eq7RateLaw &eq7) {
      return std::make_unique<StressShapeNonlinearFilmRateLaw>(eq7, p.hertz_shape_factor, p.shape_exponent,
                                                               p.shape_decay_exponent, p.disc_film_fraction);
    });
  }

  PSCREEP_REGISTER_RATE_LAW(StressShapeNonlinearFilmRateLaw, StressShapeNonlinearFilmRateLaw::registered_name,
                            "the eq7 nonlinear film law at the axis driving force s(a0/a) X of the stress-shape factor "
                            "(eq7 stress shape's entries, Disc film fraction)")
}  // namespace pscreep::laws
