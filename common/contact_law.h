// The normal elastic law of one contact (docs/physics.md, "Contact laws"): force, stressed
// radius, stiffness and stored energy from the approach Delta h, and the inverse from the
// force. A contact is described by its modulus E*, its equivalent radius r_ij and its flat
// radius a0 (common/contact_family.h gives them for each family). Laws are plugins
// (common/plugin_registry.h) chosen by `Contact law/Model` (default digby,
// laws/digby_contact_law.h).
//
// Cost: a call is one virtual dispatch. A solver that needs the inner loop inlined can hold
// the concrete class (DigbyContactLaw is final, its members are inline), or dispatch once
// per solve on `name()`.
#pragma once

#include "digby.h"
#include "plugin_registry.h"

#include <memory>
#include <string>

namespace pscreep
{
  /// The state of one loaded contact.
  using ContactState = digby::ContactState;

  class NormalContactLaw
  {
  public:
    virtual ~NormalContactLaw() = default;
    /// Registered name and one line with its parameters (written to the outputs).
    virtual std::string description() const = 0;

    /// Force, radius and stiffness dN/dDelta h at approach Delta h (displacement control);
    /// force 0, radius a0 and stiffness 0 for Delta h <= 0.
    virtual ContactState state_from_approach(double E_star, double r_ij, double a0, double approach) const = 0;
    /// Approach, radius and stiffness at force N >= 0 (force control).
    virtual ContactState state_from_force(double E_star, double r_ij, double a0, double force) const = 0;
    /// Elastic energy U(Delta h) = integral of N dDelta h, J.
    virtual double elastic_energy(double E_star, double r_ij, double a0, double approach) const = 0;

    double contact_force(double E_star, double r_ij, double a0, double approach) const
    {
      return state_from_approach(E_star, r_ij, a0, approach).force;
    }
  };

  using ContactLawRegistry = PluginRegistry<NormalContactLaw>;

  /// Section "Contact law": Model (default digby) and the parameters of every registered law.
  struct ContactLawParameters
  {
    LawChoice<NormalContactLaw> law{"digby"};
    void add_parameters(dealii::ParameterHandler &prm) { law.add_parameters(prm, "Contact law"); }
  };
  /// Builds the law that `Contact law/Model` names.
  std::unique_ptr<NormalContactLaw> create_contact_law(const ContactLawParameters &parameters);
  /// The default law with its default parameters (Digby), for code without an input file.
  const NormalContactLaw &default_contact_law();
}  // namespace pscreep

#define PSCREEP_REGISTER_CONTACT_LAW(Class, name, description) \
  PSCREEP_REGISTER_PLUGIN(::pscreep::NormalContactLaw, Class, name, description)
