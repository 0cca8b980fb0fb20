// The flat geometries of the one-contact model (common/flat_geometry.h): the effective flat
// against the cap it generalises, its first-order convergence (analytic), the continuity of its
// convergence path, the inversion of Digby behind the measurement, and the joint fit of its
// flat fraction with alpha and beta.
#include "../../calibration/convergence_path.h"
#include "../../calibration/convergence_time_fit.h"
#include "../../calibration/effective_flat.h"
#include "../../common/input_error.h"
#include "../../laws/cap_flat_geometry.h"
#include "../../laws/effective_flat_geometry.h"
#include "../calibration/eq7_stand_in.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pscreep;
using namespace pscreep::laws;
using namespace pscreep::calibration;

namespace
{
  const Material quartz;
  const CapFlatGeometry cap;

  std::vector<FamilyContact> contacts()
  {
    return {{ContactFamily::grain_grain, 40e-6, 40e-6},
            {ContactFamily::grain_grain, 30e-6, 50e-6},
            {ContactFamily::grain_wall, 40e-6, 0.}};
  }

  Eq7TrajectoryCase hertz_case(ContactFamily family)
  {
    Eq7TrajectoryCase c;
    c.family = family;
    return c;  // R = 40 um, N = 0.5 N, 873 K, f_r = 1, a0 = 0
  }
}  // namespace

TEST(FlatGeometry, CapIsTheDefaultAndTheEffectiveFlatIsChosenByName)
{
  EXPECT_EQ(default_flat_geometry().description(), cap.description());
  FlatGeometryParameters p;
  dealii::ParameterHandler prm;
  p.add_parameters(prm);
  prm.parse_input_from_string("subsection Flat geometry\n set Model = effective flat\n set Flat fraction = 0.6\nend\n");
  const auto g = create_flat_geometry(p);
  const auto *e = dynamic_cast<const EffectiveFlatGeometry *>(g.get());
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->flat_fraction, 0.6);
}

TEST(FlatGeometry, EveryRegisteredGeometryRoundTripsThroughJsonByItsName)
{
  // Each geometry writes its registered name and parameters; the registry builds it again from them.
  for (const auto &[name, entry] : FlatGeometryRegistry::instance().entries())
    {
      const auto g = plugin_from_json<FlatGeometry>({{"model", name}}, "Flat geometry", "test");
      EXPECT_EQ(g->name(), name);
      const auto back = flat_geometry_from_json(flat_geometry_json(*g), "test");
      EXPECT_EQ(back->description(), g->description()) << name;
      EXPECT_EQ(flat_geometry_json(*back), flat_geometry_json(*g)) << name;
    }
  // The law files' format: {"model": ..., "flat_fraction": ...}; "fitted" and *_error are metadata.
  const EffectiveFlatGeometry e(0.69);
  EXPECT_EQ(flat_geometry_json(e), nlohmann::json({{"model", "effective flat"}, {"flat_fraction", 0.69}}));
  const auto read = flat_geometry_from_json(
    {{"model", "effective flat"}, {"flat_fraction", 0.6}, {"fitted", true}, {"flat_fraction_error", 0.01}}, "test");
  EXPECT_EQ(flat_geometry_parameter(*read, "Flat fraction"), 0.6);
  EXPECT_EQ(flat_geometry_with(*read, "Flat fraction", 0.5)->description(), EffectiveFlatGeometry(0.5).description());
  EXPECT_EQ(flat_geometry_from_json(nullptr, "test")->description(), cap.description());
  // Unknown model, a parameter of another geometry, a value out of range: one-line InputErrors.
  EXPECT_THROW(flat_geometry_from_json({{"model", "bowl"}}, "test"), InputError);
  EXPECT_THROW(flat_geometry_from_json({{"model", "cap"}, {"flat_fraction", 0.5}}, "test"), InputError);
  EXPECT_THROW(flat_geometry_from_json({{"model", "effective flat"}, {"flat_fraction", 1.5}}, "test"), InputError);
  EXPECT_THROW(flat_geometry_from_json({{"flat_fraction", 0.5}}, "test"), InputError);
}

TEST(FlatGeometry, TheDefaultModelIsAutomaticAndBuildsTheCap)
{
  FlatGeometryParameters p;
  dealii::ParameterHandler prm;
  p.add_parameters(prm);
  EXPECT_TRUE(p.is_default());
  EXPECT_EQ(create_flat_geometry(p)->description(), cap.description());
  prm.parse_input_from_string("subsection Flat geometry\n set Model = cap\nend\n");
  EXPECT_FALSE(p.is_default());  // an explicit cap is a choice
  EXPECT_EQ(create_flat_geometry(p)->description(), cap.description());
}

TEST(FlatGeometry, EffectiveFlatWithFractionOneIsTheCapExactly)
{
  const EffectiveFlatGeometry one(1.);
  for (const FamilyContact &c : contacts())
    for (double dh : {0., 1e-9, 1e-7, 2e-6, 8e-6})
      {
        const double h0 = (c.on_wall() ? c.r_i : c.r_i + c.r_j) - dh;
        EXPECT_EQ(one.flat_radius(c, h0), cap.flat_radius(c, h0));
        EXPECT_EQ(one.stressed_flat_radius(c, h0), cap.flat_radius(c, h0));
      }
  for (double a0_cap : {0.2e-6, 3e-6, 9.7e-6})  // from prepared flats too
    for (double a0_start : {0., 0.2e-6, 2.5e-6})
      {
        if (a0_cap < a0_start) continue;
        EXPECT_EQ(one.elastic_flat_radius(a0_cap, a0_start), a0_cap);
      }
  // and so is the whole one-contact path
  for (ContactFamily f : {ContactFamily::grain_grain, ContactFamily::grain_wall})
    {
      const ConvergencePath a(hertz_case(f), quartz, 2e-6), b(hertz_case(f), quartz, 2e-6, default_contact_law(), one);
      EXPECT_EQ(a.convergence(), b.convergence());
    }
}

TEST(FlatGeometry, EffectiveFlatIsAFixedFractionOfTheCapNeverAboveIt)
{
  const EffectiveFlatGeometry g(0.7);
  for (const FamilyContact &c : contacts())
    for (double dh : {1e-9, 1e-7, 2e-6, 8e-6})
      {
        const double h0 = (c.on_wall() ? c.r_i : c.r_i + c.r_j) - dh;
        const double a0 = g.flat_radius(c, h0), a0_cap = cap.flat_radius(c, h0);
        EXPECT_NEAR(a0 / a0_cap, 0.7, 1e-15);
        EXPECT_LE(a0, a0_cap);
        EXPECT_EQ(g.stressed_flat_radius(c, h0), a0_cap);
      }
  EXPECT_THROW(EffectiveFlatGeometry(0.), InputError);
  EXPECT_THROW(EffectiveFlatGeometry(1.2), InputError);
}

TEST(FlatGeometry, APreparedFlatIsKeptAndPhiActsOnTheDissolvedAreaOnly)
{
  // a0^2 = a0_start^2 + phi^2 (a0_cap^2 - a0_start^2): exactly a0_start before any dissolution,
  // between phi a0_cap and a0_cap after, and phi a0_cap once the start is negligible.
  const EffectiveFlatGeometry g(0.7);
  for (double a0_start : {0.2e-6, 2.5e-6, 9.4e-6})
    {
      EXPECT_EQ(g.elastic_flat_radius(a0_start, a0_start), a0_start);
      for (double grow : {1e-6, 1e-2, 0.5, 3.})
        {
          const double a0_cap = a0_start * (1. + grow), a0 = g.elastic_flat_radius(a0_cap, a0_start);
          EXPECT_NEAR((a0 * a0 - a0_start * a0_start) / (a0_cap * a0_cap - a0_start * a0_start), 0.49, 1e-9);
          EXPECT_LE(a0, a0_cap);
          EXPECT_GE(a0, 0.7 * a0_cap);
          EXPECT_EQ(g.stressed_flat_radius(a0_cap, a0_start), a0_cap);
        }
      EXPECT_NEAR(g.elastic_flat_radius(1e4 * a0_start, a0_start) / (0.7e4 * a0_start), 1., 1e-7);
    }
}

TEST(FlatGeometry, EarlyConvergenceIsOneMinusPhiSquaredOfTheDissolution)
{
  // At fixed N Digby's approach falls with the flat as dDelta h/d(a0^2) = -1/r_ij at a0 = 0, and
  // the cap has a0^2 = r_ij Delta u to first order (both families): so c = (1 - phi^2) Delta u
  // for a young Hertz contact (the cap, phi = 1: no first-order convergence at all).
  for (ContactFamily f : {ContactFamily::grain_grain, ContactFamily::grain_wall})
    for (double phi : {1., 0.9, 0.7, 0.4})
      {
        const EffectiveFlatGeometry g(phi);
        const ContactAtConstantForce contact(hertz_case(f), quartz, default_contact_law(), g);
        const double du = 1e-6 * 40e-6;
        EXPECT_NEAR(contact.convergence(du) / du, 1. - phi * phi, 2e-3) << family_name(f) << " phi " << phi;
        // So does one with a small prepared flat (0.2 um, a new contact's), since phi acts on
        // the dissolved area: the form in the radius would give 1 - phi instead.
        Eq7TrajectoryCase prepared = hertz_case(f);
        prepared.initial_flat_radius = 0.2e-6;
        const ContactAtConstantForce flat(prepared, quartz, default_contact_law(), g);
        EXPECT_NEAR(flat.convergence(du) / du, 1. - phi * phi, 2e-3) << family_name(f) << " phi " << phi;
      }
}

TEST(FlatGeometry, ConvergencePathIsContinuousAndMatchesTheOde)
{
  // Along the path the convergence grows, never faster than the dissolution (the approach falls
  // as the flat grows), and the quadrature agrees with the ODE integration of the same model.
  const EffectiveFlatGeometry g(0.7);
  const Eq7RateLaw law(0.8, 0.05);
  for (ContactFamily f : {ContactFamily::grain_grain, ContactFamily::grain_wall})
    {
      Eq7TrajectoryCase c = hertz_case(f);
      c.film_retardation = 1e-3;
      const Eq7Trajectory ode = integrate_eq7_trajectory(c, quartz, law, 2e-6, 1e-10, default_contact_law(), g);
      const ConvergencePath path(c, quartz, ode.convergence.back(), default_contact_law(), g);
      const Eq7Trajectory p = path.trajectory(law);
      EXPECT_EQ(p.convergence.front(), 0.);
      for (std::size_t k = 1; k < p.convergence.size(); ++k)
        {
          ASSERT_GT(p.convergence[k], p.convergence[k - 1]) << k;
          ASSERT_LE(p.convergence[k] - p.convergence[k - 1], (1. + 1e-9) * (p.delta_u[k] - p.delta_u[k - 1])) << k;
        }
      const std::size_t n = ode.time.size();
      for (std::size_t k : {n / 3, n - 1})
        EXPECT_NEAR(path.times_to_convergence(law, {ode.convergence[k]})[0] / ode.time[k], 1., 3e-5);
    }
}

TEST(EffectiveFlat, InvertsDigbyAtTheForce)
{
  const double E = quartz.contact_modulus_grain_grain(), r = 40e-6, N = 0.5;
  const NormalContactLaw &law = default_contact_law();
  for (double a0 : {1e-7, 1e-6, 5e-6, 12e-6})
    {
      const double dh = law.state_from_force(E, r, a0, N).approach;
      EXPECT_NEAR(effective_flat_radius(law, E, r, N, dh) / a0, 1., 1e-9);
    }
  EXPECT_EQ(effective_flat_radius(law, E, r, N, 1.01 * law.state_from_force(E, r, 0., N).approach), 0.);
}

TEST(FlatFractionFit, RecoversAlphaBetaAndThePhiOfAStandIn)
{
  // "FEM" = eq. 7 (alpha 1.4, beta 0.09) along Digby and the effective flat with phi = 0.7, as an
  // ODE to Delta u = 0.05 R, 4 cases in both regimes; the fit starts from the cap's neighbourhood
  // (phi 0.95) and the default coefficients.
  const Eq7RateLaw truth(1.4, 0.09);
  const EffectiveFlatGeometry stand_in_geometry(0.7);
  std::vector<ConvergenceTimes> data;
  for (const CalibrationCase &c :
       case_matrix({ContactFamily::grain_grain, ContactFamily::grain_wall}, {40e-6}, {0.5}, {0.}, {873.}, {1., 1e-3}))
    {
      data.push_back(
        convergence_times(c, pscreep_test::eq7_stand_in(c, quartz, truth, 0.05, 1e-9, stand_in_geometry), quartz, 12));
      // At the first level (1 % of the final convergence) the stand-in's ODE output, interpolated
      // between its first few steps, errs by up to 1.2 % in time: not a property of the fit.
      data.back().levels.erase(data.back().levels.begin());
      data.back().fem_times.erase(data.back().fem_times.begin());
    }
  Eq7FitParameters s;
  s.fit_flat_fraction = true;
  s.flat_fraction_start = 0.95;
  const Eq7FitResult r = fit_eq7_to_convergence_times(data, s);
  EXPECT_NEAR(r.flat_fraction, 0.7, 1e-3);
  EXPECT_GT(r.flat_fraction_error, 0.);
  EXPECT_NEAR(r.alpha / 1.4, 1., 2e-3);
  EXPECT_NEAR(r.beta / 0.09, 1., 2e-3);
  EXPECT_EQ(r.n_parameters, 2u);
  // on the cap, the same data are not fitted by alpha and beta alone
  s.fit_flat_fraction = false;
  EXPECT_GT(fit_eq7_to_convergence_times(data, s).max_abs_residual, 0.1);
}

TEST(FlatGeometry, TheRateLawsFlatCountsAPreparedFlatWithItsShare)
{
  // a0_law^2 = a0_cap^2 - (1 - w) a0_start^2: the cap's flat at w = 1 (bitwise, the default, and
  // the cap geometry's stressed flat), the dissolved area only at w = 0, continuous at Delta u = 0
  // (sqrt(w) a0_start), a Hertz start unchanged by any w; never above the cap's flat.
  const EffectiveFlatGeometry full(0.69), half(0.69, 0.5), none(0.69, 0.);
  EXPECT_EQ(EffectiveFlatGeometry().prepared_flat_share, 1.);
  for (double a0_start : {0., 0.2e-6, 2.5e-6})
    for (double a0_cap : {a0_start, a0_start + 1e-9, 1.5 * a0_start + 1e-7, 4e-6 + a0_start})
      {
        EXPECT_EQ(full.law_flat_radius(a0_cap, a0_start), a0_cap);
        EXPECT_EQ(cap.law_flat_radius(a0_cap, a0_start), cap.stressed_flat_radius(a0_cap, a0_start));
        for (const auto *g : {&half, &none})
          {
            const double law = g->law_flat_radius(a0_cap, a0_start), w = g->prepared_flat_share;
            EXPECT_NEAR(law * law, a0_cap * a0_cap - (1. - w) * a0_start * a0_start, 1e-12 * a0_cap * a0_cap + 1e-30);
            EXPECT_LE(law, a0_cap);
            if (a0_start == 0.)
              {
                EXPECT_EQ(law, a0_cap);
              }
          }
      }
  EXPECT_NEAR(half.law_flat_radius(2e-6 * (1. + 1e-12), 2e-6) / (std::sqrt(0.5) * 2e-6), 1., 1e-9);
  EXPECT_EQ(none.law_flat_radius(2e-6, 2e-6), 0.);
  EXPECT_THROW(EffectiveFlatGeometry(0.69, 1.2), InputError);
  // by name and back; the default share writes no entry (law files fitted before it read the same)
  EXPECT_FALSE(flat_geometry_json(full).contains("prepared_flat_share"));
  const auto back = flat_geometry_from_json(flat_geometry_json(half), "test");
  EXPECT_EQ(flat_geometry_parameter(*back, "Prepared flat share"), 0.5);
  EXPECT_EQ(back->law_flat_radius(3e-6, 2e-6), half.law_flat_radius(3e-6, 2e-6));
  // the one-contact model gives the law that flat, the contact law the stressed one
  Eq7TrajectoryCase c = hertz_case(ContactFamily::grain_grain);
  c.initial_flat_radius = 2e-6;
  const ContactAtConstantForce with_half(c, quartz, default_contact_law(), half),
    with_full(c, quartz, default_contact_law(), full);
  for (double du : {1e-9, 1e-7, 1e-6})
    {
      EXPECT_EQ(with_half.state(du).radius, with_full.state(du).radius);
      EXPECT_EQ(with_half.stressed_flat_radius(du), with_full.law_flat_radius(du));
      const double f = with_full.law_flat_radius(du);
      EXPECT_NEAR(with_half.law_flat_radius(du), std::sqrt(f * f - 0.5 * 4e-12), 1e-12 * f);
    }
}
