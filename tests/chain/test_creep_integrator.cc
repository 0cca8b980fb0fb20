// The embedded Bogacki-Shampine integrator against ODEs with known solutions.
#include "../../common/creep_integrator.h"
#include "../../common/input_error.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pscreep;

namespace
{
  // y' = 1/y (a creep-like law: the rate falls as the state grows), y = sqrt(y0^2 + 2t).
  double integrate_to(double t_end, double rtol, unsigned long *steps = nullptr)
  {
    CreepIntegrator::Settings s;
    s.relative_tolerance = rtol;
    s.absolute_tolerance = 1e-12;
    CreepIntegrator integ([](const std::vector<double> &y, std::vector<double> &f) { f[0] = 1. / y[0]; }, s);
    integ.initialize(0., {1e-3});
    while (integ.time() < t_end) integ.step(t_end);
    if (steps) *steps = integ.accepted_steps();
    return integ.state()[0];
  }
}  // namespace

TEST(CreepIntegrator, ErrorFollowsTheTolerance)
{
  const double t_end = 1e4, exact = std::sqrt(1e-6 + 2. * t_end);
  const double e4 = std::abs(integrate_to(t_end, 1e-4) / exact - 1.);
  const double e6 = std::abs(integrate_to(t_end, 1e-6) / exact - 1.);
  EXPECT_LT(e4, 1e-3);
  EXPECT_LT(e6, 1e-5);
  EXPECT_LT(e6, e4 / 10.);  // tightening the tolerance 100x reduces the error > 10x
}

TEST(CreepIntegrator, StepGrowsByOrdersOfMagnitude)
{
  unsigned long steps = 0;
  integrate_to(1e8, 1e-5, &steps);
  // 11 decades of time from a 1e-9 s first step: geometric growth keeps this to a few hundred steps.
  EXPECT_LT(steps, 600u);
}

TEST(CreepIntegrator, DenseOutputIsAccurate)
{
  CreepIntegrator::Settings s;
  s.relative_tolerance = 1e-8;
  CreepIntegrator integ([](const std::vector<double> &y, std::vector<double> &f) { f[0] = -y[0]; }, s);
  integ.initialize(0., {1.});
  integ.step(0.5);
  const double tm = 0.5 * (integ.previous_time() + integ.time());
  EXPECT_NEAR(integ.interpolate(tm)[0], std::exp(-tm), 1e-6);
  EXPECT_EQ(integ.interpolate(integ.time())[0], integ.state()[0]);
}

TEST(CreepIntegrator, FailingRateIsReported)
{
  CreepIntegrator::Settings s;
  CreepIntegrator integ([](const std::vector<double> &y, std::vector<double> &f) {
                          if (y[0] > 1.5) throw ConvergenceError("equilibrium failed");
                          f[0] = 1.;
                        }, s);
  integ.initialize(0., {1.});
  EXPECT_THROW(while (true) integ.step(), ConvergenceError);
  EXPECT_THROW(CreepIntegrator([](const std::vector<double> &, std::vector<double> &) {},
                               CreepIntegrator::Settings{-1., 1e-12, 0., 1e30, 50}),
               InputError);
}
