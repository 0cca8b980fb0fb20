// A test rate law added as one file plus its registration line (nothing else edited):
// dissolution control with a plain coefficient C, d(Delta u)/dt = C K_s (Omega_s/kT) N/(pi a^2).
#include "../../common/parameters.h"
#include "../../common/rate_law.h"

namespace pscreep::laws
{
  class LinearStressRateLaw : public RateLaw
  {
  public:
    explicit LinearStressRateLaw(double c) : coefficient(c) {}
    double convergence_rate(const ContactKinetics &k, double force, double radius) const override
    {
      return coefficient * k.dissolution_rate_Ks * k.stress_to_driving_force() * force / (pi * radius * radius);
    }
    std::string description() const override { return "linear stress, C = " + format_number(coefficient); }

    struct Parameters : LawParameters
    {
      double coefficient = 1.;
      void add_parameters(dealii::ParameterHandler &prm) override
      {
        prm.enter_subsection("Linear stress");
        add_parameter(prm, "Coefficient", coefficient, "-", "C.", dealii::Patterns::Double(0.));
        prm.leave_subsection();
      }
    };
    static std::unique_ptr<RateLaw> create(const Parameters &p)
    {
      return std::make_unique<LinearStressRateLaw>(p.coefficient);
    }

    double coefficient;
  };

  PSCREEP_REGISTER_RATE_LAW(LinearStressRateLaw, "linear stress", "test law: C K_s X")
}  // namespace pscreep::laws
