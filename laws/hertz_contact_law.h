// Hertz's law of two elastic spheres: Digby's eqs. 5-6 with a0 = 0 whatever the flats, so that
// the truncation of the grains carries no load (`Contact law/Model = hertz`). A comparison
// law: with it the aggregate's stiffness ignores the flats that preparation and creep make.
#pragma once

#include "../common/contact_law.h"

namespace pscreep::laws
{
  class HertzContactLaw final : public NormalContactLaw
  {
  public:
    std::string description() const override { return "hertz (eqs. 5-6 with a0 = 0: the flats carry no load)"; }
    ContactState state_from_approach(double E_star, double r_ij, double, double approach) const override
    {
      return digby::state_from_approach(E_star, r_ij, 0., approach);
    }
    ContactState state_from_force(double E_star, double r_ij, double, double force) const override
    {
      return digby::state_from_force(E_star, r_ij, 0., force);
    }
    double elastic_energy(double E_star, double r_ij, double, double approach) const override
    {
      return digby::elastic_energy(E_star, r_ij, 0., approach);
    }

    using Parameters = LawParameters;
    static std::unique_ptr<NormalContactLaw> create(const Parameters &) { return std::make_unique<HertzContactLaw>(); }
  };
}  // namespace pscreep::laws
