// A test contact law added as one file plus its registration line (nothing else edited):
// the flat punch, a contact of constant radius a0, N = E* a0 Delta h (Digby's law as
// Delta h -> 0), stiffness E* a0, energy E* a0 Delta h^2 / 2.
#include "../../common/contact_law.h"

namespace pscreep::laws
{
  class FlatPunchContactLaw : public NormalContactLaw
  {
  public:
    std::string description() const override { return "flat punch"; }
    ContactState state_from_approach(double E_star, double, double a0, double approach) const override
    {
      ContactState c;
      c.radius = a0;
      c.approach = approach;
      if (approach > 0.)
        {
          c.stiffness = E_star * a0;
          c.force = c.stiffness * approach;
        }
      return c;
    }
    ContactState state_from_force(double E_star, double r_ij, double a0, double force) const override
    {
      return state_from_approach(E_star, r_ij, a0, force / (E_star * a0));
    }
    double elastic_energy(double E_star, double, double a0, double approach) const override
    {
      return approach > 0. ? 0.5 * E_star * a0 * approach * approach : 0.;
    }

    using Parameters = LawParameters;
    static std::unique_ptr<NormalContactLaw> create(const Parameters &)
    {
      return std::make_unique<FlatPunchContactLaw>();
    }
  };

  PSCREEP_REGISTER_CONTACT_LAW(FlatPunchContactLaw, "flat punch", "test law: constant radius a0")
}  // namespace pscreep::laws
