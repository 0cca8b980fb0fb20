#include "nonlinear_film_rate_law.h"

#include "eq7_calibrated_file.h"

#include "../common/input_error.h"
#include "../common/parameters.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace pscreep::laws
{
  NonlinearFilmRateLaw::NonlinearFilmRateLaw(const Eq7RateLaw &eq7_, double w) : eq7(eq7_), disc_film_fraction(w)
  {
    if (!(w >= 0. && w <= 1.)) throw_out_of_range("Rate law/Disc film fraction", w, "in [0, 1]");
    if (eq7.transition_exponent != 1.)
      throw InputError("Rate law/Transition exponent = " + format_number(eq7.transition_exponent) +
                       ": the eq7 nonlinear film law balances its two fluxes in series (q = 1); set it to 1");
    source = eq7.source;
  }

  namespace
  {
    // kappa I0(kappa) / (2 I1(kappa)) - 1 (the disc's film resistance over R_d): its series
    // kappa^2/8 - kappa^4/192 where the difference would cancel, the asymptotic form
    // kappa/2 (1 + 1/(2 kappa) + 3/(8 kappa^2)) - 1 where I0 and I1 overflow.
    double disc_resistance_ratio(double kappa)
    {
      const double k2 = kappa * kappa;
      if (kappa < 0.1) return k2 / 8. - k2 * k2 / 192.;
      if (kappa > 700.) return 0.5 * kappa * (1. + 0.5 / kappa + 0.375 / k2) - 1.;
      return kappa * std::cyl_bessel_i(0., kappa) / (2. * std::cyl_bessel_i(1., kappa)) - 1.;
    }
  }  // namespace

  double NonlinearFilmRateLaw::diffusion_resistance(const ContactKinetics &k, double radius) const
  {
    const double R_f = eq7.beta * k.solid_density * radius * radius / (k.fluid_density * k.interface_diffusivity_Z);
    if (disc_film_fraction == 0.) return R_f;
    const double R_d = eq7.alpha / k.dissolution_rate_Ks;
    const double R_disc = R_d > 0. ? R_d * disc_resistance_ratio(std::sqrt(8. * R_f / R_d)) : 0.;
    return (1. - disc_film_fraction) * R_f + disc_film_fraction * R_disc;
  }

  PluginParameterValues NonlinearFilmRateLaw::parameters() const
  {
    PluginParameterValues p = eq7.parameters();
    append_film_values(p);
    return p;
  }

  void NonlinearFilmRateLaw::append_film_values(PluginParameterValues &p) const
  {
    if (disc_film_fraction != default_disc_film_fraction) p.emplace_back("Disc film fraction", disc_film_fraction);
  }

  void NonlinearFilmRateLaw::declare_film_parameter(dealii::ParameterHandler &prm, double &w)
  {
    add_parameter(prm, "Disc film fraction", w, "-",
                  "eq7 nonlinear film (and its stress-shape form): the share w of the uniform disc's own film "
                  "resistance R_d (kappa I0/(2 I1) - 1), kappa^2 = 8 R_f/R_d, in the film resistance "
                  "(1 - w) R_f + w R_disc (0: eq. 7's R_f).",
                  dealii::Patterns::Double(0., 1.));
  }

  void NonlinearFilmRateLaw::Parameters::add_parameters(dealii::ParameterHandler &prm)
  {
    Eq7RateLaw::Parameters::add_parameters(prm);
    declare_film_parameter(prm, disc_film_fraction);
  }

  double NonlinearFilmRateLaw::resistance_ratio(const ContactKinetics &k, double radius) const
  {
    const double R_dissolution = eq7.alpha / k.dissolution_rate_Ks;
    return R_dissolution > 0. ? diffusion_resistance(k, radius) / R_dissolution
                              : std::numeric_limits<double>::infinity();
  }

  double NonlinearFilmRateLaw::film_concentration_log(const ContactKinetics &k, double X, double radius) const
  {
    if (!(X > 0.) || radius <= 0.) return 0.;
    const double r = resistance_ratio(k, radius);
    if (!std::isfinite(r)) return X;  // no reaction resistance: the film is at equilibrium with the stress
    // h(theta) = r (X - theta) - (e^theta - 1) falls and is concave: Newton from the upper bound
    // min(X, ln(1 + r X)) stays above the root and converges to it monotonically.
    double theta = std::min(X, std::log1p(r * X));
    for (unsigned int it = 0; it < 1000; ++it)
      {
        const double h = r * (X - theta) - std::expm1(theta);
        const double next = std::max(0., theta + h / (r + std::exp(theta)));
        if (!(next < theta) || theta - next <= 4. * std::numeric_limits<double>::epsilon() * theta) return next;
        theta = next;
      }
    throw ConvergenceError("eq7 nonlinear film: the film balance did not converge (X = " + format_number(X) +
                           ", R_f/R_d = " + format_number(r) + ")");
  }

  double NonlinearFilmRateLaw::rate_at_driving_force(const ContactKinetics &k, double X, double radius) const
  {
    if (!(X > 0.) || radius <= 0.) return 0.;
    const double theta = film_concentration_log(k, X, radius);
    const double r = resistance_ratio(k, radius);
    // Either side of the balance; the one without cancellation.
    if (r <= 1.) return eq7.multiplier_F * k.dissolution_rate_Ks * (X - theta) / eq7.alpha;
    return eq7.multiplier_F * std::expm1(theta) / diffusion_resistance(k, radius);
  }

  double NonlinearFilmRateLaw::convergence_rate(const ContactKinetics &k, double force, double radius) const
  {
    if (force <= 0. || radius <= 0.) return 0.;
    return rate_at_driving_force(k, k.stress_to_driving_force() * force / (pi * radius * radius), radius);
  }

  std::string NonlinearFilmRateLaw::description() const
  {
    std::ostringstream s;
    s.precision(10);
    s << "eq. 7 with the nonlinear film (X - theta)/R_d = (e^theta - 1)/R_f: alpha = " << eq7.alpha
      << ", beta = " << eq7.beta << ", F = " << eq7.multiplier_F;
    if (disc_film_fraction != 0.) s << ", disc film w = " << disc_film_fraction;
    s << " (" << source << ")";
    return s.str();
  }

  std::unique_ptr<RateLaw> NonlinearFilmRateLaw::create(const Parameters &p)
  {
    return create_eq7_form(p, registered_name, [&](const Eq7RateLaw &eq7) {
      return std::make_unique<NonlinearFilmRateLaw>(eq7, p.disc_film_fraction);
    });
  }

  PSCREEP_REGISTER_RATE_LAW(NonlinearFilmRateLaw, NonlinearFilmRateLaw::registered_name,
                            "eq. 7 with the film's nonlinear driving force: reaction (X - theta)/R_d balanced by "
                            "film diffusion (e^theta - 1)/R_f, theta = ln(c/c0) (eq7's entries, Disc film fraction)")
}  // namespace pscreep::laws
