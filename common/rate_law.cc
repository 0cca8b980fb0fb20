#include "rate_law.h"

#include "input_error.h"
#include "parameters.h"

#include <deal.II/base/parameter_handler.h>

#include <nlohmann/json.hpp>

#include <sstream>

namespace pscreep
{
  Eq7RateLaw::Eq7RateLaw(double alpha_, double beta_, double multiplier_F_)
    : alpha(alpha_), beta(beta_), multiplier_F(multiplier_F_)
  {
    if (!(alpha >= 0.) || !(beta >= 0.) || !(alpha + beta > 0.))
      throw InputError("eq. 7 coefficients alpha = " + std::to_string(alpha) + ", beta = " +
                       std::to_string(beta) + ": both must be >= 0 and not both 0");
    require_positive("Rate law/Rate multiplier F", multiplier_F, "");
  }

  double Eq7RateLaw::convergence_rate(const ContactKinetics &k, double force, double radius) const
  {
    if (force <= 0. || radius <= 0.) return 0.;
    const double mean_stress = force / (pi * radius * radius);
    const double resistance = alpha / k.dissolution_rate_Ks +
                              beta * k.solid_density * radius * radius /
                                (k.fluid_density * k.interface_diffusivity_Z);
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
    s << "eq. 7: alpha = " << alpha << ", beta = " << beta << ", F = " << multiplier_F << " ("
      << source << ")";
    return s.str();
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
    const std::string file = prm.get("Coefficients file");
    prm.leave_subsection();
    std::string source = "default coefficients";
    if (alpha != 1. || beta != 0.125) source = "coefficients from the input file";
    if (!file.empty())
      {
        nlohmann::json j;
        try
          {
            j = nlohmann::json::parse(read_text_file(file));
            alpha = j.at("coefficients").at("alpha").get<double>();
            beta = j.at("coefficients").at("beta").get<double>();
          }
        catch (const nlohmann::json::exception &e)
          {
            throw InputError("parameter 'Rate law/Coefficients file' = '" + file +
                             "': not a calibrated law file (" + e.what() + ")");
          }
        source = "calibrated, from " + file;
      }
    auto law = std::make_unique<Eq7RateLaw>(alpha, beta, F);
    law->source = source;
    return law;
  }
}  // namespace pscreep
