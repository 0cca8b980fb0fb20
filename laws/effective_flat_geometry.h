// The effective flat of a dissolved contact (docs/calibration.md, "The effective flat"): the
// contact FEM dissolves a rounded bowl, deepest at the centre of the stressed disc, not a flat
// cap. Elastically such a profile acts like a flat smaller than the cap's at the same lowest
// point: measured on the 40 FEM cases of the shipped calibration, the flat a0_eff for which
// Digby's approach equals the FEM's is 0.67-0.87 of the cap's (0.69-0.70 at the start, in every
// case). The law a0 = phi a0_cap(h0) keeps that ratio constant; `Flat fraction` phi = 1 is the cap
// geometry exactly. `Flat geometry/Model = effective flat`.
#pragma once

#include "../common/flat_geometry.h"

namespace pscreep
{
  class EffectiveFlatGeometry final : public FlatGeometry
  {
  public:
    static constexpr double default_flat_fraction = 0.72;
    /// phi in (0, 1]; throws InputError otherwise.
    explicit EffectiveFlatGeometry(double flat_fraction = default_flat_fraction);

    std::string description() const override;
    double flat_radius(const FamilyContact &contact, double h0) const override
    {
      return flat_fraction * contact.flat_radius(h0);
    }
    /// Throws InputError if a0 / phi is not below the smaller grain radius.
    double centre_distance(const FamilyContact &contact, double a0) const override;

    struct Parameters : LawParameters
    {
      double flat_fraction = default_flat_fraction;
      void add_parameters(dealii::ParameterHandler &prm) override;
    };
    static std::unique_ptr<FlatGeometry> create(const Parameters &p)
    {
      return std::make_unique<EffectiveFlatGeometry>(p.flat_fraction);
    }

    const double flat_fraction;
  };
}  // namespace pscreep
