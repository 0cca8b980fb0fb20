#include "digby_contact_law.h"

namespace pscreep::laws
{
  PSCREEP_REGISTER_CONTACT_LAW(DigbyContactLaw, "digby",
                               "Digby's law of two truncated spheres (eqs. 5-6), Hertz when a0 = 0")
}  // namespace pscreep::laws
