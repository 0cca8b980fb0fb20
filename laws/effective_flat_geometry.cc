#include "effective_flat_geometry.h"

#include "../common/input_error.h"

#include <sstream>

namespace pscreep
{
  EffectiveFlatGeometry::EffectiveFlatGeometry(double phi) : flat_fraction(phi)
  {
    if (!(phi > 0. && phi <= 1.)) throw_out_of_range("Flat geometry/Flat fraction", phi, "in (0, 1]");
  }

  std::string EffectiveFlatGeometry::description() const
  {
    std::ostringstream s;
    s.precision(6);
    s << "effective flat: elastic flat a0 = " << flat_fraction << " x the cap's, stressed radius with the cap's flat";
    return s.str();
  }

  double EffectiveFlatGeometry::centre_distance(const FamilyContact &contact, double a0) const
  {
    const double a0_cap = a0 / flat_fraction;
    const double r_min = contact.on_wall() ? contact.r_i : std::min(contact.r_i, contact.r_j);
    if (!(a0_cap < r_min))
      {
        std::ostringstream m;
        m << "effective flat geometry: a flat of " << a0 << " m needs a cap of " << a0_cap
          << " m, not below the grain radius " << r_min << " m";
        throw InputError(m.str());
      }
    return contact.centre_distance(a0_cap);
  }

  void EffectiveFlatGeometry::Parameters::add_parameters(dealii::ParameterHandler &prm)
  {
    add_parameter(prm, "Flat fraction", flat_fraction, "-",
                  "effective flat: a0 = phi a0_cap, the flat radius as a fraction phi of the cap's at the same "
                  "h0 (1: the cap geometry).",
                  dealii::Patterns::Double(0., 1.));
  }
}  // namespace pscreep

PSCREEP_REGISTER_FLAT_GEOMETRY(EffectiveFlatGeometry, "effective flat",
                                  "a0 = Flat fraction x the cap's a0 (the elastic flat of a rounded dissolved "
                                  "profile; 1: the cap)")
