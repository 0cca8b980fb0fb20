#include "contact_family.h"

#include "cap_geometry.h"
#include "digby.h"
#include "input_error.h"

namespace pscreep
{
  std::string family_name(ContactFamily family)
  {
    return family == ContactFamily::grain_grain ? "grain-grain" : "grain-wall";
  }

  ContactFamily parse_family(const std::string &parameter, const std::string &name)
  {
    if (name == "grain-grain") return ContactFamily::grain_grain;
    if (name == "grain-wall") return ContactFamily::grain_wall;
    throw InputError("parameter '" + parameter + "' = '" + name +
                     "' is not a contact family: must be grain-grain or grain-wall");
  }

  double FamilyContact::contact_modulus(const Material &material) const
  {
    return on_wall() ? material.contact_modulus_grain_wall() : material.contact_modulus_grain_grain();
  }

  double FamilyContact::equivalent_radius() const
  {
    return on_wall() ? digby::equivalent_radius_wall(r_i) : digby::equivalent_radius(r_i, r_j);
  }

  double FamilyContact::flat_radius(double h0) const
  {
    return on_wall() ? cap_geometry::flat_radius_grain_wall(r_i, h0)
                     : cap_geometry::flat_radius_grain_grain(r_i, r_j, h0);
  }

  double FamilyContact::centre_distance(double a0) const
  {
    return on_wall() ? cap_geometry::centre_distance_grain_wall(r_i, a0)
                     : cap_geometry::centre_distance_grain_grain(r_i, r_j, a0);
  }
}  // namespace pscreep
