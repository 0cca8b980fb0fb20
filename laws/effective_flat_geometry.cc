#include "effective_flat_geometry.h"

#include "../common/input_error.h"

#include <cmath>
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

  double EffectiveFlatGeometry::elastic_flat_radius(double a0_cap, double a0_start) const
  {
    // Written so that a Hertz start gives phi a0_cap and phi = 1 the cap's a0_cap bitwise, and
    // an undissolved contact (a0_cap <= a0_start) keeps its flat exactly.
    if (a0_start == 0.) return flat_fraction * a0_cap;
    if (!(a0_cap > a0_start)) return a0_cap;
    const double q = a0_start / a0_cap;
    return flat_fraction * a0_cap * std::sqrt(1. + (1. / (flat_fraction * flat_fraction) - 1.) * q * q);
  }

  void EffectiveFlatGeometry::Parameters::add_parameters(dealii::ParameterHandler &prm)
  {
    add_parameter(prm, "Flat fraction", flat_fraction, "-",
                  "effective flat: a0 = phi a0_cap, the flat radius as a fraction phi of the cap's at the same "
                  "h0 (1: the cap geometry).",
                  dealii::Patterns::Double(0., 1.));
  }
}  // namespace pscreep

PSCREEP_REGISTER_FLAT_GEOMETRY(EffectiveFlatGeometry, EffectiveFlatGeometry::registered_name,
                                  "a0 = Flat fraction x the cap's a0 (the elastic flat of a rounded dissolved "
                                  "profile; 1: the cap)")
