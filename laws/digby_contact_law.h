// Digby's law of two truncated spheres, eqs. 5-6 of docs/physics.md (Hertz when a0 = 0):
// the default contact law, `Contact law/Model = digby`. Final, with inline members, so that
// code holding a DigbyContactLaw calls common/digby.h directly.
#pragma once

#include "../common/contact_law.h"

namespace pscreep::laws
{
  class DigbyContactLaw final : public NormalContactLaw
  {
  public:
    std::string description() const override { return "digby (eqs. 5-6; Hertz for a0 = 0)"; }
    ContactState state_from_approach(double E_star, double r_ij, double a0, double approach) const override
    {
      return digby::state_from_approach(E_star, r_ij, a0, approach);
    }
    ContactState state_from_force(double E_star, double r_ij, double a0, double force) const override
    {
      return digby::state_from_force(E_star, r_ij, a0, force);
    }
    double elastic_energy(double E_star, double r_ij, double a0, double approach) const override
    {
      return digby::elastic_energy(E_star, r_ij, a0, approach);
    }

    using Parameters = LawParameters;
    static std::unique_ptr<NormalContactLaw> create(const Parameters &) { return std::make_unique<DigbyContactLaw>(); }
  };
}  // namespace pscreep::laws
