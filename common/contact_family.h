// The two families of contacts (docs/physics.md, "Contact families"): two grains, or a grain
// on a rigid insoluble wall. A family fixes the contact modulus E*, the equivalent radius
// r_ij and the cap geometry that turns the unloaded centre distance h0 into the flat radius
// a0; this is the one place where the code chooses between the two.
#pragma once

#include "material.h"

#include <string>

namespace pscreep
{
  enum class ContactFamily
  {
    grain_grain,  // two grains of radii r_i, r_j: E* = E_Y/(1-nu^2), 2/r_ij = 1/r_i + 1/r_j
    grain_wall    // grain r_i on a rigid wall: E* = 2 E_Y/(1-nu^2), r_ij = 2 r_i
  };

  /// "grain-grain" or "grain-wall" (the spelling of the input files and outputs).
  std::string family_name(ContactFamily family);
  /// Inverse of family_name(); throws InputError naming `parameter` for anything else.
  ContactFamily parse_family(const std::string &parameter, const std::string &name);

  /// One contact of a family: grains of radii r_i and r_j (r_j is ignored against a wall).
  struct FamilyContact
  {
    ContactFamily family = ContactFamily::grain_grain;
    double r_i = 0., r_j = 0.;  // m

    /// A contact between two identical grains of radius r, or of that grain on a wall.
    static FamilyContact identical_grains(ContactFamily family, double r) { return {family, r, r}; }

    bool on_wall() const { return family == ContactFamily::grain_wall; }
    /// E* of Digby's law, Pa.
    double contact_modulus(const Material &material) const;
    /// r_ij, m.
    double equivalent_radius() const;
    /// Flat radius a0 of the caps at unloaded centre(-to-wall) distance h0 (0 if they do not
    /// touch), m.
    double flat_radius(double h0) const;
    /// Inverse: the unloaded centre(-to-wall) distance h0 at which the flat radius is a0, m.
    double centre_distance(double a0) const;
  };
}  // namespace pscreep
