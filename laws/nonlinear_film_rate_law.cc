#include "nonlinear_film_rate_law.h"

#include "eq7_calibrated_file.h"

#include "../common/input_error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace pscreep
{
  NonlinearFilmRateLaw::NonlinearFilmRateLaw(const Eq7RateLaw &eq7_) : eq7(eq7_)
  {
    if (eq7.transition_exponent != 1.)
      throw InputError("Rate law/Transition exponent = " + format_number(eq7.transition_exponent) +
                       ": the eq7 nonlinear film law balances its two fluxes in series (q = 1); set it to 1");
    source = eq7.source;
  }

  double NonlinearFilmRateLaw::diffusion_resistance(const ContactKinetics &k, double radius) const
  {
    return eq7.beta * k.solid_density * radius * radius / (k.fluid_density * k.interface_diffusivity_Z);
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
      << ", beta = " << eq7.beta << ", F = " << eq7.multiplier_F << " (" << source << ")";
    return s.str();
  }

  std::unique_ptr<RateLaw> NonlinearFilmRateLaw::create(const Parameters &p)
  {
    return create_eq7_form(p, registered_name, [&](const Eq7RateLaw &eq7) {
      return std::make_unique<NonlinearFilmRateLaw>(eq7);
    });
  }
}  // namespace pscreep

PSCREEP_REGISTER_RATE_LAW(NonlinearFilmRateLaw, NonlinearFilmRateLaw::registered_name,
                          "eq. 7 with the film's nonlinear driving force: reaction (X - theta)/R_d balanced by "
                          "film diffusion (e^theta - 1)/R_f, theta = ln(c/c0) (eq7's entries)")
