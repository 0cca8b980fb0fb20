// The effective flat of a dissolved contact (docs/calibrated_laws.md, "The flat geometry"): the
// contact FEM dissolves a rounded bowl, deepest at the centre of the stressed disc, not a flat
// cap. Elastically such a profile acts like a flat smaller than the cap's at the same lowest
// point: on the 40 FEM cases of the shipped calibration, the flat a0_eff for which Digby's
// approach equals the FEM's is 0.68-0.72 of the cap's at the start in every case, 0.67-0.85 by
// Delta u = 0.1 R. The law: the elastic flat is a0 = phi a0_cap(h0) (a young contact converges
// by (1 - phi^2) Delta u, the cap's by nothing to first order), while the stressed radius that
// the rate law sees stays Digby's with the cap's flat (the bowl spans the cap's disc: the FEM's
// stressed radius is 1.0-1.16 x that, against up to 1.5 x Digby's with phi a0_cap).
// A contact that starts from a flat a0_start (prepared: elastic by construction) keeps it at
// Delta u = 0 and phi applies to the dissolved part of the flat's area:
// a0^2 = a0_start^2 + phi^2 (a0_cap^2 - a0_start^2) (docs/physics.md, "Flat geometry").
// `Flat fraction` phi = 1 is the cap geometry exactly. `Flat geometry/Model = effective flat`.
// The flat the rate law sees (its stress shape, a0/a) is the cap's flat, or with `Prepared flat
// share` w < 1 a0_law^2 = a0_cap^2 - (1 - w) a0_start^2: a prepared flat counts with the share w
// of its area, the dissolved area in full (w = 0.5 on the contact FEM: docs/calibrated_laws.md, "A
// nonlinear film"; 1, the default: the cap's flat, bitwise).
#pragma once

#include "../common/flat_geometry.h"

namespace pscreep::laws
{
  class EffectiveFlatGeometry final : public FlatGeometry
  {
  public:
    static constexpr double default_flat_fraction = 0.69;  // measured: docs/calibrated_laws.md
    /// phi in (0, 1]; throws InputError otherwise.
    static constexpr double default_prepared_flat_share = 1.;
    /// phi in (0, 1], w in [0, 1]; throws InputError otherwise.
    explicit EffectiveFlatGeometry(double flat_fraction = default_flat_fraction,
                                   double prepared_flat_share = default_prepared_flat_share);

    static constexpr const char *registered_name = "effective flat";
    std::string description() const override;
    std::string name() const override { return registered_name; }
    /// Flat fraction; Prepared flat share only where it is not the default (the JSON of a law
    /// file fitted without it stays as it was).
    PluginParameterValues parameters() const override;
    /// a0 = phi a0_cap from a Hertz start; from a flat a0_start (prepared, elastic) phi applies
    /// to the dissolved area only: a0^2 = a0_start^2 + phi^2 (a0_cap^2 - a0_start^2).
    double elastic_flat_radius(double a0_cap, double a0_start) const override;
    using FlatGeometry::elastic_flat_radius;
    /// The profile spans the cap's disc: the stressed radius is Digby's with the cap's flat.
    double stressed_flat_radius(double a0_cap, double) const override { return a0_cap; }
    using FlatGeometry::stressed_flat_radius;
    /// a0_cap; with w < 1 sqrt(a0_cap^2 - (1 - w) a0_start^2) (sqrt(w) a0_cap while a0_cap <= a0_start).
    double law_flat_radius(double a0_cap, double a0_start) const override;

    struct Parameters : LawParameters
    {
      double flat_fraction = default_flat_fraction, prepared_flat_share = default_prepared_flat_share;
      void add_parameters(dealii::ParameterHandler &prm) override;
    };
    static std::unique_ptr<FlatGeometry> create(const Parameters &p)
    {
      return std::make_unique<EffectiveFlatGeometry>(p.flat_fraction, p.prepared_flat_share);
    }

    const double flat_fraction, prepared_flat_share;
  };
}  // namespace pscreep::laws
