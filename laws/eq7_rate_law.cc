#include "eq7_rate_law.h"

#include "eq7_calibrated_file.h"

#include "../common/input_error.h"
#include "../common/parameters.h"

#include <deal.II/base/parameter_handler.h>

#include <cmath>
#include <sstream>

namespace pscreep::laws
{
  Eq7RateLaw::Eq7RateLaw(double alpha_, double beta_, double multiplier_F_, double q)
      : alpha(alpha_), beta(beta_), multiplier_F(multiplier_F_), transition_exponent(q)
  {
    require_positive("Rate law/Transition exponent", transition_exponent, "");
    if (!(alpha >= 0.) || !(beta >= 0.) || !(alpha + beta > 0.))
      throw InputError("eq. 7 coefficients alpha = " + format_number(alpha) + ", beta = " + format_number(beta) +
                       ": both must be >= 0 and not both 0");
    require_positive("Rate law/Rate multiplier F", multiplier_F, "");
  }

  double Eq7RateLaw::convergence_rate(const ContactKinetics &k, double force, double radius) const
  {
    if (force <= 0. || radius <= 0.) return 0.;
    const double mean_stress = force / (pi * radius * radius);
    const double R_dissolution = alpha / k.dissolution_rate_Ks;
    const double R_diffusion = beta * k.solid_density * radius * radius / (k.fluid_density * k.interface_diffusivity_Z);
    const double q = transition_exponent;
    const double resistance =
      q == 1. ? R_dissolution + R_diffusion : std::pow(std::pow(R_dissolution, q) + std::pow(R_diffusion, q), 1. / q);
    return multiplier_F * k.stress_to_driving_force() * mean_stress / resistance;
  }

  double Eq7RateLaw::dissolution_controlled_rate(const ContactKinetics &k, double force, double radius) const
  {
    const double X = k.stress_to_driving_force() * force / (pi * radius * radius);
    return multiplier_F * k.dissolution_rate_Ks * X / alpha;
  }

  double Eq7RateLaw::diffusion_controlled_rate(const ContactKinetics &k, double force, double radius) const
  {
    const double X = k.stress_to_driving_force() * force / (pi * radius * radius);
    return multiplier_F * k.fluid_density * k.interface_diffusivity_Z * X / (beta * k.solid_density * radius * radius);
  }

  bool Eq7RateLaw::has_default_coefficients() const
  {
    return alpha == default_alpha && beta == default_beta && transition_exponent == default_transition_exponent;
  }

  std::string Eq7RateLaw::description() const
  {
    std::ostringstream s;
    s.precision(10);
    s << "eq. 7: alpha = " << alpha << ", beta = " << beta << ", F = " << multiplier_F;
    if (transition_exponent != 1.) s << ", q = " << transition_exponent;
    s << " (" << source << ")";
    return s.str();
  }

  Eq7RateLaw Eq7RateLaw::from_calibrated_file(const std::string &path, const std::string &parameter,
                                              double multiplier_F)
  {
    const auto law = read_calibrated_rate_law(path, parameter, registered_name, multiplier_F);
    return static_cast<const Eq7RateLaw &>(*law);
  }

  PluginParameterValues Eq7RateLaw::parameters() const
  {
    return {{"Alpha", alpha},
            {"Beta", beta},
            {"Rate multiplier F", multiplier_F},
            {"Transition exponent", transition_exponent}};
  }

  void Eq7RateLaw::Parameters::add_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Double;
    add_parameter(prm, "Alpha", alpha, "-", "eq7: coefficient of the dissolution resistance alpha/K_s.", Double(0.));
    add_parameter(prm, "Beta", beta, "-", "eq7: coefficient of the diffusion resistance beta rho_s a^2/(rho_f Z).",
                  Double(0.));
    add_parameter(prm, "Rate multiplier F", multiplier_F, "-", "eq7: plain multiplier F.", Double(0.));
    add_parameter(prm, "Transition exponent", transition_exponent, "-",
                  "eq7: optional shape parameter q: resistances combine as (R_d^q + R_f^q)^(1/q); 1 = eq. 7.",
                  Double(0.));
    add_parameter(prm, "Coefficients file", coefficients_file, "path",
                  "eq7: a calibrated law file written by `pscreep calibrate` (JSON). When set, its "
                  "alpha, beta and q replace Alpha, Beta and Transition exponent, and its validity "
                  "ranges are checked. Empty: use Alpha and Beta.",
                  dealii::Patterns::Anything());
  }

  std::unique_ptr<RateLaw> Eq7RateLaw::create(const Parameters &p)
  {
    if (!p.coefficients_file.empty())
      return std::make_unique<Eq7RateLaw>(
        from_calibrated_file(p.coefficients_file, "Rate law/Coefficients file", p.multiplier_F));
    auto law = std::make_unique<Eq7RateLaw>(p.alpha, p.beta, p.multiplier_F, p.transition_exponent);
    if (!law->has_default_coefficients()) law->source = "coefficients from the input file";
    return law;
  }

  PSCREEP_REGISTER_RATE_LAW(Eq7RateLaw, Eq7RateLaw::registered_name,
                            "eq. 7, dissolution and film-diffusion resistances in series (Alpha, Beta, "
                            "Rate multiplier F, Transition exponent, Coefficients file)")
}  // namespace pscreep::laws
