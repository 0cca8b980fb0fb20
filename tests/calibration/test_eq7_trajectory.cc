// A single contact evolved by eq. 7 alone, against a closed-form solution and the chain.
#include "../../chain/chain_creep.h"
#include "../../laws/eq7_rate_law.h"
#include "../../calibration/eq7_trajectory.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pscreep;
using namespace pscreep::laws;
using namespace pscreep::chain;
using namespace pscreep::calibration;

TEST(Eq7Trajectory, DiffusionControlledMatchesQuadrature)
{
  // Pure diffusion control (alpha = 0), grain on a wall: d(du)/dt = C / a^4 with
  // C = 8 rho_f Z Omega N / (pi kT rho_s), so the time to dissolve du is the integral of
  // a(du)^4 / C, with a from Digby's law on the flat a0^2 = R^2 - (h0 - du)^2 (midpoint rule).
  const Material quartz;
  Eq7TrajectoryCase c;
  c.family = ContactFamily::grain_wall;
  c.initial_flat_radius = 5e-6;
  c.force = 1e-3;  // tiny force: a = a0 to 1e-3
  const Eq7RateLaw law(0., 0.125);
  const Eq7Trajectory t = integrate_eq7_trajectory(c, quartz, law, 2e-6, 1e-8);
  const ContactKinetics k = quartz.kinetics(c.temperature, c.film_retardation);
  const double C = k.fluid_density * k.interface_diffusivity_Z * k.stress_to_driving_force() * c.force /
                   (0.125 * k.solid_density * pi);
  // quadrature of dt = a^4/C d(du) along the recorded a(du), Simpson on a fine reconstruction
  const double R = c.grain_radius, h0 = std::sqrt(R * R - 25e-12);
  const int n = 20000;
  double t_exact = 0.;
  for (int i = 0; i < n; ++i)
    {
      const double du = (i + 0.5) * 2e-6 / n;
      const double a0 = std::sqrt(R * R - (h0 - du) * (h0 - du));
      const double a = digby::state_from_force(quartz.contact_modulus_grain_wall(), 2. * R, a0, c.force).radius;
      t_exact += std::pow(a, 4) / C * 2e-6 / n;
    }
  EXPECT_NEAR(time_to_reach(t.time, t.delta_u, 2e-6) / t_exact, 1., 1e-4);
}

TEST(Eq7Trajectory, SameAsAChainOfOneGrainPair)
{
  // A chain of one grain between two walls has two wall contacts with the same force: each
  // follows the grain-wall trajectory.
  const Material quartz;
  ChainSetup setup;
  setup.n_grains = 1;
  setup.initial_flat_grain_wall = 3e-6;
  setup.pressure = 0.5 / (4. * 40e-6 * 40e-6);
  const GrainChain chain(setup, quartz);
  ChainRunParameters run;
  run.stop_strain = 0.05;
  run.report_strains = {};
  run.integrator.relative_tolerance = 1e-7;
  const Eq7RateLaw law;
  const ChainResult res = run_chain_creep(chain, quartz.kinetics(873., 1.), law, run);

  Eq7TrajectoryCase c;
  c.family = ContactFamily::grain_wall;
  c.initial_flat_radius = 3e-6;
  c.force = 0.5;
  const Eq7Trajectory t = integrate_eq7_trajectory(c, quartz, law, res.final_delta_u[0], 1e-7);
  EXPECT_NEAR(time_to_reach(t.time, t.delta_u, res.final_delta_u[0]) / res.time.back(), 1., 1e-4);
}
