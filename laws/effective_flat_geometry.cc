#include "effective_flat_geometry.h"

#include "../common/input_error.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pscreep::laws
{
  EffectiveFlatGeometry::EffectiveFlatGeometry(double phi, double w) : flat_fraction(phi), prepared_flat_share(w)
  {
    if (!(phi > 0. && phi <= 1.)) throw_out_of_range("Flat geometry/Flat fraction", phi, "in (0, 1]");
    if (!(w >= 0. && w <= 1.)) throw_out_of_range("Flat geometry/Prepared flat share", w, "in [0, 1]");
  }

  PluginParameterValues EffectiveFlatGeometry::parameters() const
  {
    PluginParameterValues p{{"Flat fraction", flat_fraction}};
    if (prepared_flat_share != default_prepared_flat_share) p.emplace_back("Prepared flat share", prepared_flat_share);
    return p;
  }

  double EffectiveFlatGeometry::law_flat_radius(double a0_cap, double a0_start) const
  {
    // Written so that w = 1 and a Hertz start give a0_cap bitwise; continuous at Delta u = 0,
    // where a0_cap = a0_start up to rounding (sqrt(w) a0_start).
    if (prepared_flat_share == 1. || a0_start == 0. || !(a0_cap > 0.)) return a0_cap;
    const double q = std::min(1., a0_start / a0_cap);
    return a0_cap * std::sqrt(1. - (1. - prepared_flat_share) * q * q);
  }

  std::string EffectiveFlatGeometry::description() const
  {
    std::ostringstream s;
    s.precision(6);
    s << "effective flat: elastic flat a0 = " << flat_fraction << " x the cap's, stressed radius with the cap's flat";
    if (prepared_flat_share != default_prepared_flat_share)
      s << ", the rate law's flat with " << prepared_flat_share << " of a prepared flat's area";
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
    add_parameter(prm, "Prepared flat share", prepared_flat_share, "-",
                  "effective flat: the share w of a prepared flat's area in the flat the rate law sees (its stress "
                  "shape): a0_law^2 = a0_cap^2 - (1 - w) a0_start^2 (1: the cap's flat; 0: the dissolved area only).",
                  dealii::Patterns::Double(0., 1.));
  }

  PSCREEP_REGISTER_FLAT_GEOMETRY(EffectiveFlatGeometry, EffectiveFlatGeometry::registered_name,
                                 "a0 = Flat fraction x the cap's a0 (the elastic flat of a rounded dissolved "
                                 "profile; 1: the cap)")
}  // namespace pscreep::laws
