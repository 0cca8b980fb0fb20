#include "stress_shape_rate_law.h"

#include "eq7_calibrated_file.h"

#include "../common/input_error.h"
#include "../common/parameters.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace pscreep::laws
{
  StressShapeRateLaw::StressShapeRateLaw(const Eq7RateLaw &eq7_, double s_H, double k, double m)
      : eq7(eq7_), hertz_shape_factor(s_H), shape_exponent(k), shape_decay_exponent(m)
  {
    require_positive("Rate law/Hertz shape factor", hertz_shape_factor, "");
    require_positive("Rate law/Shape exponent", shape_exponent, "");
    require_positive("Rate law/Shape decay exponent", shape_decay_exponent, "");
    source = eq7.source;
  }

  double StressShapeRateLaw::shape_factor(double flat_radius, double radius) const
  {
    const double x = radius > 0. ? std::clamp(flat_radius / radius, 0., 1.) : 0.;
    if (shape_decay_exponent == 1.) return hertz_shape_factor + (1. - hertz_shape_factor) * std::pow(x, shape_exponent);
    return 1. + (hertz_shape_factor - 1.) * std::pow(1. - std::pow(x, shape_exponent), shape_decay_exponent);
  }

  double StressShapeRateLaw::convergence_rate_at_flat(const ContactKinetics &k, double force, double radius,
                                                      double flat_radius) const
  {
    return shape_factor(flat_radius, radius) * eq7.convergence_rate(k, force, radius);
  }

  double StressShapeRateLaw::convergence_rate(const ContactKinetics &, double, double) const
  {
    throw std::logic_error("the eq7 stress shape law needs the flat radius: call convergence_rate_at_flat");
  }

  std::string StressShapeRateLaw::shape_formula() const
  {
    return shape_decay_exponent == 1. ? "s_H + (1 - s_H)(a0/a)^k" : "1 + (s_H - 1)(1 - (a0/a)^k)^m";
  }

  std::string StressShapeRateLaw::shape_values() const
  {
    std::ostringstream s;
    s.precision(10);
    s << ", s_H = " << hertz_shape_factor << ", k = " << shape_exponent;
    if (shape_decay_exponent != 1.) s << ", m = " << shape_decay_exponent;
    return s.str();
  }

  std::string StressShapeRateLaw::description() const
  {
    std::ostringstream s;
    s.precision(10);
    s << "eq. 7 x stress shape " << shape_formula() << ": alpha = " << eq7.alpha << ", beta = " << eq7.beta
      << ", F = " << eq7.multiplier_F;
    if (eq7.transition_exponent != 1.) s << ", q = " << eq7.transition_exponent;
    s << shape_values() << " (" << source << ")";
    return s.str();
  }

  PluginParameterValues StressShapeRateLaw::parameters() const
  {
    PluginParameterValues p = eq7.parameters();
    p.emplace_back("Hertz shape factor", hertz_shape_factor);
    p.emplace_back("Shape exponent", shape_exponent);
    if (shape_decay_exponent != default_shape_decay_exponent)
      p.emplace_back("Shape decay exponent", shape_decay_exponent);
    return p;
  }

  PluginParameterValues StressShapeRateLaw::coefficients() const
  {
    PluginParameterValues c = eq7.coefficients();
    c.emplace_back("Hertz shape factor", hertz_shape_factor);
    return c;
  }

  void StressShapeRateLaw::Parameters::add_parameters(dealii::ParameterHandler &prm)
  {
    Eq7RateLaw::Parameters::add_parameters(prm);
    using dealii::Patterns::Double;
    add_parameter(prm, "Hertz shape factor", hertz_shape_factor, "-",
                  "eq7 stress shape: s_H, the factor on eq. 7 of a contact without a flat (a0 = 0; 1.5: the axis "
                  "stress of Hertz over its mean).",
                  Double(0.));
    add_parameter(prm, "Shape exponent", shape_exponent, "-",
                  "eq7 stress shape: k in s = s_H + (1 - s_H)(a0/a)^k (2: the share of the stressed disc the flat "
                  "covers).",
                  Double(0.));
    add_parameter(prm, "Shape decay exponent", shape_decay_exponent, "-",
                  "eq7 stress shape: m in s = 1 + (s_H - 1)(1 - (a0/a)^k)^m (1: s_H + (1 - s_H)(a0/a)^k; 3 with "
                  "k = 2: the factor the contact FEM asks for).",
                  Double(0.));
  }

  std::unique_ptr<RateLaw> StressShapeRateLaw::create(const Parameters &p)
  {
    return create_eq7_form(p, registered_name, [&](const Eq7RateLaw &eq7) {
      return std::make_unique<StressShapeRateLaw>(eq7, p.hertz_shape_factor, p.shape_exponent, p.shape_decay_exponent);
    });
  }

  PSCREEP_REGISTER_RATE_LAW(StressShapeRateLaw, StressShapeRateLaw::registered_name,
                            "eq. 7 x a stress-shape factor s_H + (1 - s_H)(a0/a)^k of the flat a0 over the stressed "
                            "radius a (eq7's entries, Hertz shape factor, Shape exponent, Shape decay exponent)")
}  // namespace pscreep::laws
