// The unloaded geometry of a dissolved contact (docs/physics.md, "Flat geometry"): the flat
// radius a0 that the contact law (Digby) sees when the unloaded centre(-to-wall) distance is
// h0, i.e. after a dissolved thickness Delta u = h0(0) - h0. Geometries are plugins
// (common/plugin_registry.h) chosen by `Flat geometry/Model`: `cap` (the default, the
// truncated spheres of common/cap_geometry.h) or another law of laws/. A geometry is a function
// of h0 alone (no per-contact state): the chain and the DEM can call it wherever they call the
// cap geometry now.
#pragma once

#include "contact_family.h"
#include "plugin_registry.h"

#include <memory>
#include <string>

namespace pscreep
{
  class FlatGeometry
  {
  public:
    virtual ~FlatGeometry() = default;
    /// Registered name and one line with its coefficients (written to the outputs).
    virtual std::string description() const = 0;
    /// Flat radius a0 of `contact` at unloaded centre(-to-wall) distance h0 (0 if the
    /// undissolved spheres do not touch), m.
    virtual double flat_radius(const FamilyContact &contact, double h0) const = 0;
    /// Inverse of flat_radius: the h0 at which the flat radius is a0 (< the grain radius), m.
    virtual double centre_distance(const FamilyContact &contact, double a0) const = 0;
    /// The flat whose contact-law radius at the force is the stressed radius a that the rate
    /// law sees, m: flat_radius() itself, but for a profile whose elastic flat is smaller than
    /// the disc it spans (the effective flat).
    virtual double stressed_flat_radius(const FamilyContact &contact, double h0) const
    {
      return flat_radius(contact, h0);
    }
  };

  using FlatGeometryRegistry = PluginRegistry<FlatGeometry>;

  /// Section "Flat geometry": Model (default cap) and the parameters of every registered geometry.
  struct FlatGeometryParameters
  {
    LawChoice<FlatGeometry> geometry{"cap"};
    void add_parameters(dealii::ParameterHandler &prm) { geometry.add_parameters(prm, "Flat geometry"); }
  };
  /// Builds the geometry that `Flat geometry/Model` names.
  std::unique_ptr<FlatGeometry> create_flat_geometry(const FlatGeometryParameters &parameters);
  /// The default geometry with its default parameters (the cap), for code without an input file.
  const FlatGeometry &default_flat_geometry();
}  // namespace pscreep

#define PSCREEP_REGISTER_FLAT_GEOMETRY(Class, name, description) \
  PSCREEP_REGISTER_PLUGIN(::pscreep::FlatGeometry, Class, name, description)
