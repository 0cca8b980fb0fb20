#include "contact_law.h"

namespace pscreep
{
  void declare_contact_law_parameters(dealii::ParameterHandler &prm)
  {
    ContactLawRegistry::instance().declare_parameters(prm, "Contact law", "digby");
  }

  std::unique_ptr<NormalContactLaw> create_contact_law(dealii::ParameterHandler &prm)
  {
    return ContactLawRegistry::instance().create(prm, "Contact law");
  }

  const NormalContactLaw &default_contact_law()
  {
    static const std::unique_ptr<NormalContactLaw> law = [] {
      dealii::ParameterHandler prm;
      declare_contact_law_parameters(prm);
      return create_contact_law(prm);
    }();
    return *law;
  }
}  // namespace pscreep
