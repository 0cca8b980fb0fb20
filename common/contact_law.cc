#include "contact_law.h"

namespace pscreep
{
  std::unique_ptr<NormalContactLaw> create_contact_law(const ContactLawParameters &parameters)
  {
    return parameters.law.create();
  }

  const NormalContactLaw &default_contact_law()
  {
    static const std::unique_ptr<NormalContactLaw> law = [] {
      ContactLawParameters parameters;
      dealii::ParameterHandler prm;
      parameters.add_parameters(prm);
      return create_contact_law(parameters);
    }();
    return *law;
  }
}  // namespace pscreep
