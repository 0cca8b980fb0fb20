#include "hertz_contact_law.h"

namespace pscreep::laws
{
  PSCREEP_REGISTER_CONTACT_LAW(HertzContactLaw, "hertz",
                               "Hertz's law of elastic spheres (eqs. 5-6 with a0 = 0): the flats carry no load")
}  // namespace pscreep::laws
