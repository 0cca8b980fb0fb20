// The 1-D chain: equilibrium against a hand computation with Digby's law, both loading
// modes, time-step convergence, and an independent high-order reference integration (GSL).
#include "../../chain/chain_creep.h"
#include "../../laws/eq7_rate_law.h"
#include "../../common/cap_geometry.h"
#include "../../common/input_error.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <gtest/gtest.h>

#include <cmath>

using namespace pscreep;
using namespace pscreep::laws;
using namespace pscreep::chain;

namespace
{
  const Material quartz;
  const double r = 40e-6;

  ChainSetup default_setup(ChainLoading mode)
  {
    ChainSetup s;
    s.loading = mode;
    return s;
  }

  double time_to_strain(ChainLoading mode, double rtol, double strain = 0.14)
  {
    const GrainChain chain(default_setup(mode), quartz);
    ChainRunParameters run;
    run.integrator.relative_tolerance = rtol;
    run.stop_strain = strain;
    run.report_strains = {strain};
    const Eq7RateLaw law;
    const ChainResult res = run_chain_creep(chain, quartz.kinetics(873., 1.), law, run);
    EXPECT_EQ(res.stop_reason, "stop strain");
    return res.time_at_strain.at(strain);
  }
}  // namespace

TEST(GrainChain, InitialEquilibriumByHand)
{
  const GrainChain chain(default_setup(ChainLoading::oedometric), quartz);
  const ChainState s = chain.equilibrium(std::vector<double>(11, 0.));
  const double N = 4. * r * r * 80e6;
  EXPECT_DOUBLE_EQ(s.force, N);
  // By hand: 9 grain-grain contacts (r_ij = r, E*) and 2 wall contacts (r_ij = 2r, 2E*).
  const double h_gg = 2. * std::sqrt(r * r - 2.5e-6 * 2.5e-6), h_gw = std::sqrt(r * r - 9.4e-6 * 9.4e-6);
  const double dh_gg = digby::state_from_force(quartz.contact_modulus_grain_grain(), r, 2.5e-6, N).approach;
  const double dh_gw = digby::state_from_force(2. * quartz.contact_modulus_grain_grain(), 2. * r, 9.4e-6, N).approach;
  EXPECT_NEAR(s.wall_distance / (9. * (h_gg - dh_gg) + 2. * (h_gw - dh_gw)), 1., 1e-14);
  EXPECT_NEAR(s.strain, 0., 1e-15);
  EXPECT_NEAR(digby::contact_force(quartz.contact_modulus_grain_grain(), r, 2.5e-6, s.contacts[3].approach) / N, 1.,
              1e-12);
}

TEST(GrainChain, DissolutionShortensTheChainByTheCapGeometry)
{
  const GrainChain chain(default_setup(ChainLoading::oedometric), quartz);
  std::vector<double> du(11, 1e-6);
  const ChainState s = chain.equilibrium(du);
  const double h0 = 2. * std::sqrt(r * r - 2.5e-6 * 2.5e-6) - 1e-6;
  EXPECT_NEAR(s.flat_radius[5] / cap_geometry::flat_radius_grain_grain(r, r, h0), 1., 1e-13);
  EXPECT_NEAR(s.flat_radius[0] / std::sqrt(r * r - std::pow(std::sqrt(r * r - 9.4e-6 * 9.4e-6) - 1e-6, 2)), 1., 1e-12);
  // By hand: L = 9 (h0_gg - dh_gg) + 2 (h0_gw - dh_gw) with the flats of the dissolved caps;
  // the larger flats also carry N with a smaller elastic approach.
  const double N = 4. * r * r * 80e6;
  const double h0_gw = std::sqrt(r * r - 9.4e-6 * 9.4e-6) - 1e-6;
  const double a0_gg = std::sqrt(r * r - 0.25 * h0 * h0), a0_gw = std::sqrt(r * r - h0_gw * h0_gw);
  const double dh_gg = digby::state_from_force(quartz.contact_modulus_grain_grain(), r, a0_gg, N).approach;
  const double dh_gw = digby::state_from_force(quartz.contact_modulus_grain_wall(), 2. * r, a0_gw, N).approach;
  const double L = 9. * (h0 - dh_gg) + 2. * (h0_gw - dh_gw);
  EXPECT_NEAR(s.wall_distance / L, 1., 1e-13);
  EXPECT_NEAR(s.strain, 1. - L / chain.initial_wall_distance(), 1e-12);
  EXPECT_LT(s.strain, 11e-6 / chain.initial_wall_distance());  // elastic recovery offsets part of it
}

TEST(GrainChain, IsostaticForceFollowsTheStrain)
{
  const GrainChain chain(default_setup(ChainLoading::isostatic), quartz);
  for (double du : {0., 1e-6, 5e-6})
    {
      const ChainState s = chain.equilibrium(std::vector<double>(11, du));
      EXPECT_NEAR(s.force / (4. * r * r * std::pow(1. - s.strain, 2) * 80e6), 1., 1e-12);
    }
}

TEST(GrainChain, TighterToleranceChangesTimeTo14PercentByLessThan0p1Percent)
{
  for (ChainLoading mode : {ChainLoading::oedometric, ChainLoading::isostatic})
    {
      const double t1 = time_to_strain(mode, 1e-5), t2 = time_to_strain(mode, 1e-6);
      EXPECT_LT(std::abs(t1 / t2 - 1.), 1e-3) << t1 << " vs " << t2;
    }
}

namespace
{
  struct OdeContext
  {
    const GrainChain *chain;
    ContactKinetics kinetics;
    Eq7RateLaw law;
  };
  int ode_rhs(double, const double y[], double f[], void *p)
  {
    auto *c = static_cast<OdeContext *>(p);
    std::vector<double> du(y, y + c->chain->n_contacts()), rates;
    c->chain->convergence_rates(c->chain->equilibrium(du), c->kinetics, c->law, rates);
    std::copy(rates.begin(), rates.end(), f);
    return GSL_SUCCESS;
  }
}  // namespace

TEST(GrainChain, AgreesWithIndependentRK8Reference)
{
  // GSL's Runge-Kutta Prince-Dormand (8,9) at a tight tolerance, sampled on a fine time grid,
  // then the time to 5% strain located by bisection between grid points of the reference.
  const GrainChain chain(default_setup(ChainLoading::oedometric), quartz);
  OdeContext ctx{&chain, quartz.kinetics(873., 1.), Eq7RateLaw()};
  gsl_odeiv2_system sys{ode_rhs, nullptr, chain.n_contacts(), &ctx};
  gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-6, 1e-13, 1e-10);
  std::vector<double> y(chain.n_contacts(), 0.);
  double t = 0., strain = 0., t_prev = 0.;
  std::vector<double> y_prev = y;
  while (strain < 0.05)
    {
      t_prev = t;
      y_prev = y;
      const double t_next = t == 0. ? 1. : t * 1.01;
      ASSERT_EQ(gsl_odeiv2_driver_apply(d, &t, t_next, y.data()), GSL_SUCCESS);
      strain = chain.equilibrium(y).strain;
    }
  // refine inside [t_prev, t] by re-integrating from y_prev with bisection on the end time
  double lo = t_prev, hi = t;
  for (int it = 0; it < 60; ++it)
    {
      const double mid = 0.5 * (lo + hi);
      std::vector<double> ym = y_prev;
      double tm = t_prev;
      gsl_odeiv2_driver_reset(d);
      ASSERT_EQ(gsl_odeiv2_driver_apply(d, &tm, mid, ym.data()), GSL_SUCCESS);
      (chain.equilibrium(ym).strain < 0.05 ? lo : hi) = mid;
    }
  gsl_odeiv2_driver_free(d);
  const double t_ref = 0.5 * (lo + hi);
  const double t_ours = time_to_strain(ChainLoading::oedometric, 1e-5, 0.05);
  EXPECT_LT(std::abs(t_ours / t_ref - 1.), 1e-4) << t_ours << " vs reference " << t_ref;
}

TEST(GrainChain, BadSetupIsRejected)
{
  ChainSetup s;
  s.radius = -1.;
  EXPECT_THROW(GrainChain(s, quartz), InputError);
  s = ChainSetup();
  s.initial_flat_grain_wall = 40e-6;
  EXPECT_THROW(GrainChain(s, quartz), InputError);
  s = ChainSetup();
  s.pressure = 0.;
  EXPECT_THROW(GrainChain(s, quartz), InputError);
}
