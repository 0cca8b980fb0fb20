// The unloaded geometry of a dissolved contact (docs/physics.md, "Flat geometry"): the flat
// radius a0 that the contact law (Digby) sees when the unloaded centre(-to-wall) distance is
// h0, i.e. after a dissolved thickness Delta u = h0(0) - h0. Geometries are plugins
// (common/plugin_registry.h) chosen by `Flat geometry/Model`: `cap` (the truncated spheres of
// common/cap_geometry.h; the default `auto` is the cap unless the run's law file names another)
// or another law of laws/. Each writes its name and parameters to JSON and is built from them
// by name (flat_geometry_json, flat_geometry_from_json). A geometry maps the
// cap's flat (the dissolved shape) and the flat the contact started with to the elastic flat
// of the contact law and the flat of its stressed radius: no per-contact state beyond what the
// chain and the DEM already keep. The one-contact model of the calibration, the chain and the
// DEM call it the same way.
#pragma once

#include "contact_family.h"
#include "plugin_json.h"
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
    /// The name it is registered under (`Flat geometry/Model`).
    virtual std::string name() const = 0;
    /// Its parameters as (entry of section "Flat geometry", value): with name(), what builds it
    /// again (flat_geometry_json, flat_geometry_from_json).
    virtual PluginParameterValues parameters() const { return {}; }
    /// The elastic flat a0 that the contact law sees, m, of a contact whose cap (the undissolved
    /// spheres cut at its geometric centre(-to-wall) distance) has the flat a0_cap and which had
    /// the flat a0_start when its dissolution began (Delta u = 0, where a0_cap = a0_start; 0 for
    /// a Hertz contact, > 0 for a prepared flat, which is elastic by construction).
    virtual double elastic_flat_radius(double a0_cap, double a0_start) const = 0;
    /// The flat whose contact-law radius at the contact's force is the stressed radius a that
    /// the rate law sees, m: the elastic flat itself, but for a profile whose elastic flat is
    /// smaller than the disc it spans (the effective flat: the cap's flat).
    virtual double stressed_flat_radius(double a0_cap, double a0_start) const
    {
      return elastic_flat_radius(a0_cap, a0_start);
    }
    /// The flat a0 that the rate law sees with the stressed radius (its stress shape a0/a), m:
    /// the stressed flat, unless the geometry counts a prepared flat otherwise (the effective flat).
    virtual double law_flat_radius(double a0_cap, double a0_start) const
    {
      return stressed_flat_radius(a0_cap, a0_start);
    }

    /// elastic_flat_radius(), but the cap's flat itself before any dissolution (Delta u = 0,
    /// where a0_cap is a0_start up to rounding): an undissolved contact is exactly as it was set.
    double elastic_flat_radius(double a0_cap, double a0_start, double delta_u) const
    {
      return delta_u == 0. ? a0_cap : elastic_flat_radius(a0_cap, a0_start);
    }

    /// For a contact that started as Hertz (a0_start = 0), at unloaded centre(-to-wall)
    /// distance h0: the elastic and the stressed flat (0 if the undissolved spheres do not touch).
    double flat_radius(const FamilyContact &contact, double h0) const
    {
      return elastic_flat_radius(contact.flat_radius(h0), 0.);
    }
    double stressed_flat_radius(const FamilyContact &contact, double h0) const
    {
      return stressed_flat_radius(contact.flat_radius(h0), 0.);
    }

    /// The stressed radius the rate law sees, for a contact whose elastic flat is a0 and whose
    /// contact-law radius there is `elastic_radius`: that radius, unless the stressed flat differs
    /// from a0; then `radius_at_flat(stressed flat)`, the contact law's radius at that flat and
    /// the same force. One rule for the DEM, the chain and the calibration's one-contact model.
    template <typename RadiusAtFlat>
    double stressed_radius(double a0_cap, double a0_start, double a0, double elastic_radius,
                           const RadiusAtFlat &radius_at_flat) const
    {
      const double flat = stressed_flat_radius(a0_cap, a0_start);
      return flat == a0 ? elastic_radius : radius_at_flat(flat);
    }
  };

  using FlatGeometryRegistry = PluginRegistry<FlatGeometry>;

  /// Section "Flat geometry": Model and the parameters of every registered geometry. The
  /// default Model, `auto`, is the geometry of the rate law's coefficients file if it has one,
  /// else the cap: an explicit `Model = cap` is a choice a law file may contradict.
  struct FlatGeometryParameters
  {
    LawChoice<FlatGeometry> geometry{"auto", "cap", "the geometry of the rate law's coefficients file, else cap"};
    void add_parameters(dealii::ParameterHandler &prm) { geometry.add_parameters(prm, "Flat geometry"); }
    /// Whether `Model` is the default (auto): the input asks for no particular geometry.
    bool is_default() const { return geometry.is_automatic(); }
  };
  /// A geometry as a JSON object, {"model": name, <parameter key>: value, ...} (common/plugin_json.h).
  nlohmann::json flat_geometry_json(const FlatGeometry &geometry);
  /// The geometry of such an object (the cap for null); InputError naming `what`.
  std::shared_ptr<const FlatGeometry> flat_geometry_from_json(const nlohmann::json &entry, const std::string &what);
  /// The value of the geometry's parameter `entry` ("Flat fraction"); NaN if it has none.
  double flat_geometry_parameter(const FlatGeometry &geometry, const std::string &entry);
  /// The same geometry with its parameter `entry` set to `value` (through the JSON round trip).
  std::shared_ptr<const FlatGeometry> flat_geometry_with(const FlatGeometry &geometry, const std::string &entry,
                                                         double value);
  /// Builds the geometry that `Flat geometry/Model` names.
  std::unique_ptr<FlatGeometry> create_flat_geometry(const FlatGeometryParameters &parameters);
  /// The default geometry with its default parameters (the cap), for code without an input file.
  const FlatGeometry &default_flat_geometry();
  /// The geometry of a run (chain, aggregate) whose rate law was fitted with `law_geometry`
  /// (null: not fitted with one, e.g. coefficients from the input): the input's if it chooses
  /// one (`Model` not the default), which must then be the law's (else an InputError naming
  /// `law_source`); the law's if the input leaves the default; the input's if the law has none.
  std::shared_ptr<const FlatGeometry> run_flat_geometry(const FlatGeometryParameters &parameters,
                                                        const std::shared_ptr<const FlatGeometry> &law_geometry,
                                                        const std::string &law_source);
}  // namespace pscreep

#define PSCREEP_REGISTER_FLAT_GEOMETRY(Class, name, description) \
  PSCREEP_REGISTER_PLUGIN(::pscreep::FlatGeometry, Class, name, description)
