// The cap geometry (common/cap_geometry.h): each dissolved grain is a sphere truncated by a
// plane, the flat a0 is the circle in which the undissolved spheres intersect at centre
// distance h0. The default geometry, `Flat geometry/Model = cap`.
#pragma once

#include "../common/flat_geometry.h"

namespace pscreep::laws
{
  class CapFlatGeometry final : public FlatGeometry
  {
  public:
    static constexpr const char *registered_name = "cap";
    std::string description() const override { return "cap (truncated spheres)"; }
    std::string name() const override { return registered_name; }
    double elastic_flat_radius(double a0_cap, double) const override { return a0_cap; }
    using FlatGeometry::elastic_flat_radius;

    using Parameters = LawParameters;
    static std::unique_ptr<FlatGeometry> create(const Parameters &) { return std::make_unique<CapFlatGeometry>(); }
  };
}  // namespace pscreep::laws
