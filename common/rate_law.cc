#include "rate_law.h"

#include "input_error.h"
#include "law_file_checks.h"
#include "parameters.h"

#include <deal.II/base/parameter_handler.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>
#include <sstream>

namespace pscreep
{
  Eq7RateLaw::Eq7RateLaw(double alpha_, double beta_, double multiplier_F_, double q)
    : alpha(alpha_), beta(beta_), multiplier_F(multiplier_F_), transition_exponent(q)
  {
    require_positive("Rate law/Transition exponent", transition_exponent, "");
    if (!(alpha >= 0.) || !(beta >= 0.) || !(alpha + beta > 0.))
      throw InputError("eq. 7 coefficients alpha = " + std::to_string(alpha) + ", beta = " +
                       std::to_string(beta) + ": both must be >= 0 and not both 0");
    require_positive("Rate law/Rate multiplier F", multiplier_F, "");
  }

  double Eq7RateLaw::convergence_rate(const ContactKinetics &k, double force, double radius) const
  {
    if (force <= 0. || radius <= 0.) return 0.;
    const double mean_stress = force / (pi * radius * radius);
    const double R_dissolution = alpha / k.dissolution_rate_Ks;
    const double R_diffusion =
      beta * k.solid_density * radius * radius / (k.fluid_density * k.interface_diffusivity_Z);
    const double q = transition_exponent;
    const double resistance = q == 1. ? R_dissolution + R_diffusion
                                      : std::pow(std::pow(R_dissolution, q) + std::pow(R_diffusion, q), 1. / q);
    return multiplier_F * k.stress_to_driving_force() * mean_stress / resistance;
  }

  double Eq7RateLaw::dissolution_controlled_rate(const ContactKinetics &k, double force,
                                                 double radius) const
  {
    const double X = k.stress_to_driving_force() * force / (pi * radius * radius);
    return multiplier_F * k.dissolution_rate_Ks * X / alpha;
  }

  double Eq7RateLaw::diffusion_controlled_rate(const ContactKinetics &k, double force,
                                               double radius) const
  {
    const double X = k.stress_to_driving_force() * force / (pi * radius * radius);
    return multiplier_F * k.fluid_density * k.interface_diffusivity_Z * X /
           (beta * k.solid_density * radius * radius);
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

  namespace
  {
    bool outside(const double range[2], double v) { return v < range[0] || v > range[1]; }
    std::string describe(const char *what, const double range[2], double v, const char *unit)
    {
      std::ostringstream s;
      s << what << " = " << v << " " << unit << " is outside the calibrated range [" << range[0]
        << ", " << range[1] << "] " << unit;
      return s.str();
    }
  }  // namespace

  std::vector<std::string> Eq7RateLaw::conditions_outside_validity(double T, double fr,
                                                                   double grain_radius) const
  {
    std::vector<std::string> v;
    if (!validity.known) return v;
    if (outside(validity.temperature, T)) v.push_back(describe("temperature", validity.temperature, T, "K"));
    if (outside(validity.film_retardation, fr))
      v.push_back(describe("film retardation f_r", validity.film_retardation, fr, ""));
    if (outside(validity.grain_radius, grain_radius))
      v.push_back(describe("grain radius", validity.grain_radius, grain_radius, "m"));
    return v;
  }

  bool Eq7RateLaw::contact_outside_validity(double force, double radius) const
  {
    if (!validity.known || radius <= 0.) return false;
    return outside(validity.contact_radius, radius) ||
           outside(validity.mean_stress, force / (pi * radius * radius));
  }

  std::vector<std::string> check_rate_law_validity(const Eq7RateLaw &law, double T, double fr,
                                                   double grain_radius)
  {
    const auto v = law.conditions_outside_validity(T, fr, grain_radius);
    for (const std::string &m : v)
      {
        if (law.validity_policy == "refuse")
          throw InputError("calibrated rate law (" + law.source + "): " + m +
                           " (set 'Rate law/Validity check = warn' to run anyway)");
        std::cerr << "pscreep: warning: calibrated rate law: " << m << "\n";
      }
    return v;
  }

  void declare_rate_law_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Double;
    prm.enter_subsection("Rate law");
    declare_entry(prm, "Alpha", 1., Double(0.), "-",
                  "Coefficient of the dissolution resistance alpha/K_s in eq. 7.");
    declare_entry(prm, "Beta", 0.125, Double(0.), "-",
                  "Coefficient of the diffusion resistance beta rho_s a^2/(rho_f Z) in eq. 7.");
    declare_entry(prm, "Rate multiplier F", 1., Double(0.), "-", "Plain multiplier F of eq. 7.");
    declare_entry(prm, "Transition exponent", 1., Double(0.), "-",
                  "Optional shape parameter q: resistances combine as (R_d^q + R_f^q)^(1/q); 1 = eq. 7.");
    declare_entry(prm, "Validity check", "warn", dealii::Patterns::Selection("warn|refuse"), "-",
                  "When the run's temperature, f_r or grain radius lie outside the validity ranges "
                  "of a calibrated coefficients file: warn (a warning, recorded in summary.json) or "
                  "refuse (an error before the run starts). Contacts whose a or mean stress leave the "
                  "ranges during a run are always counted and reported, never stopped.");
    declare_entry(prm, "Coefficients file", "", dealii::Patterns::Anything(), "path",
                  "A calibrated law file written by `pscreep calibrate` (JSON). When set, its "
                  "alpha and beta replace Alpha and Beta. Empty: use Alpha and Beta.");
    prm.leave_subsection();
  }

  std::unique_ptr<Eq7RateLaw> create_rate_law(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Rate law");
    double alpha = prm.get_double("Alpha"), beta = prm.get_double("Beta");
    const double F = prm.get_double("Rate multiplier F");
    double q = prm.get_double("Transition exponent");
    const std::string file = prm.get("Coefficients file");
    const std::string policy = prm.get("Validity check");
    prm.leave_subsection();
    ValidityRanges validity;
    std::string source = "default coefficients";
    if (!file.empty())
      {
        nlohmann::json j;
        try
          {
            j = nlohmann::json::parse(read_text_file(file));
            check_calibrated_law_file(j, "parameter 'Rate law/Coefficients file' = '" + file + "'");
            alpha = j.at("coefficients").at("alpha").get<double>();
            beta = j.at("coefficients").at("beta").get<double>();
            q = j.at("coefficients").value("transition_exponent", 1.);
            if (j.contains("validity"))
              {
                const auto &v = j.at("validity");
                auto range = [&](const char *key, double out[2]) {
                  out[0] = v.at(key).at(0).get<double>();
                  out[1] = v.at(key).at(1).get<double>();
                };
                range("temperature", validity.temperature);
                range("film_retardation", validity.film_retardation);
                range("grain_radius", validity.grain_radius);
                range("contact_radius", validity.contact_radius);
                range("mean_stress", validity.mean_stress);
                validity.known = true;
              }
          }
        catch (const nlohmann::json::exception &e)
          {
            throw InputError("parameter 'Rate law/Coefficients file' = '" + file +
                             "': not a calibrated law file (" + e.what() + ")");
          }
        source = "calibrated, from " + file;
      }
    if (alpha != 1. || beta != 0.125 || q != 1.)
      if (file.empty()) source = "coefficients from the input file";
    auto law = std::make_unique<Eq7RateLaw>(alpha, beta, F, q);
    law->source = source;
    law->validity = validity;
    law->validity_policy = policy;
    return law;
  }
}  // namespace pscreep
