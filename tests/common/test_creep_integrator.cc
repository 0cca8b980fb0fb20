// The embedded Bogacki-Shampine integrator against ODEs with known solutions.
#include "../../common/creep_integrator.h"
#include "../../common/input_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace pscreep;

namespace
{
  // y' = 1/y (a creep-like law: the rate falls as the state grows), y = sqrt(y0^2 + 2t).
  double integrate_to(double t_end, double rtol, unsigned long *steps = nullptr)
  {
    CreepIntegrator::Parameters s;
    s.relative_tolerance = rtol;
    s.absolute_tolerance = 1e-12;
    CreepIntegrator integ([](double, const std::vector<double> &y, std::vector<double> &f) { f[0] = 1. / y[0]; }, s);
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

TEST(CreepIntegrator, RmsNormControlsTheErrorOfManyComponents)
{
  // 100 components y_k' = c_k / y_k with y_k = sqrt(y0^2 + 2 c_k t); the rms of the scaled
  // errors is at most their max, so the rms norm takes fewer steps, and its error still
  // follows the tolerance.
  auto run = [](CreepIntegrator::Parameters::Norm norm, double rtol, unsigned long &steps) {
    CreepIntegrator::Parameters s;
    s.relative_tolerance = rtol;
    s.absolute_tolerance = 1e-12;
    s.error_norm = norm;
    const std::size_t n = 100;
    CreepIntegrator integ(
      [](double, const std::vector<double> &y, std::vector<double> &f) {
        for (std::size_t k = 0; k < y.size(); ++k) f[k] = (1. + k) / y[k];
      },
      s);
    integ.initialize(0., std::vector<double>(n, 1e-3));
    const double t_end = 1e4;
    while (integ.time() < t_end) integ.step(t_end);
    steps = integ.accepted_steps();
    double worst = 0.;
    for (std::size_t k = 0; k < n; ++k)
      worst = std::max(worst, std::abs(integ.state()[k] / std::sqrt(1e-6 + 2. * (1. + k) * t_end) - 1.));
    return worst;
  };
  unsigned long s_max = 0, s_rms = 0, s_rms_tight = 0;
  const double e_max = run(CreepIntegrator::Parameters::Norm::max, 1e-4, s_max);
  const double e_rms = run(CreepIntegrator::Parameters::Norm::rms, 1e-4, s_rms);
  const double e_rms_tight = run(CreepIntegrator::Parameters::Norm::rms, 1e-6, s_rms_tight);
  EXPECT_LE(s_rms, s_max);
  EXPECT_LT(e_max, 1e-3);
  EXPECT_LT(e_rms, 1e-3);
  EXPECT_LT(e_rms_tight, e_rms / 10.);
}

TEST(CreepIntegrator, AccurateAcrossAJumpOfTheRate)
{
  // y' = 1 + 0.5 H(y - 1): the rate jumps where y crosses 1 (as when a contact opens). The
  // error control must find the jump (local error ~ h there, not h^3) without a storm of
  // rejections, and the result stays within the tolerance.
  CreepIntegrator::Parameters s;
  s.relative_tolerance = 1e-6;
  s.absolute_tolerance = 1e-12;
  CreepIntegrator integ(
    [](double, const std::vector<double> &y, std::vector<double> &f) { f[0] = y[0] < 1. ? 1. : 1.5; }, s);
  integ.initialize(0., {0.});
  while (integ.time() < 4.) integ.step(4.);
  const double exact = 1. + 1.5 * 3.;  // y = 1 at t = 1, then 1.5 per second
  EXPECT_NEAR(integ.state()[0], exact, 1e-5 * exact);
  EXPECT_LE(integ.rejected_steps(), 15u);  // 11 today: the step homes in on the jump
}

TEST(CreepIntegrator, StepGrowsByOrdersOfMagnitude)
{
  // y' = 1/y from y0 = 1e-3 to t = 1e8 s: once y ~ sqrt(2t) the solution is self-similar, so an
  // error-controlled step must grow in proportion to t (h/t constant), over 11 decades of time,
  // never faster than the controller's factor 5 per step, and keep the solution accurate.
  CreepIntegrator::Parameters s;
  s.relative_tolerance = 1e-5;
  s.absolute_tolerance = 1e-12;
  CreepIntegrator integ([](double, const std::vector<double> &y, std::vector<double> &f) { f[0] = 1. / y[0]; }, s);
  integ.initialize(0., {1e-3});
  double first = 0., previous = 0., largest_growth = 0., h_over_t_1e4 = 0., h_over_t_1e7 = 0.;
  while (integ.time() < 1e8)
    {
      integ.step(1e8);
      const double h = integ.time() - integ.previous_time();
      if (first == 0.) first = h;
      if (previous > 0.) largest_growth = std::max(largest_growth, h / previous);
      previous = h;
      if (h_over_t_1e4 == 0. && integ.time() > 1e4) h_over_t_1e4 = h / integ.time();
      if (h_over_t_1e7 == 0. && integ.time() > 1e7) h_over_t_1e7 = h / integ.time();
    }
  std::cout << "MEASURED first step " << first << " s, h/t " << h_over_t_1e4 << " at 1e4 s and " << h_over_t_1e7
            << " at 1e7 s, largest growth " << largest_growth << ", " << integ.accepted_steps() << " steps\n";
  EXPECT_LT(first, 1e-6);                             // the start resolves the fast early rate
  EXPECT_GT(h_over_t_1e4, 0.01);                      // steps of a fair share of t ...
  EXPECT_NEAR(h_over_t_1e7 / h_over_t_1e4, 1., 0.5);  // ... the same share 3 decades later
  EXPECT_LE(largest_growth, 5. * (1. + 1e-12));       // the controller's cap
  EXPECT_LT(integ.accepted_steps(), 600u);            // hence a few hundred steps in all
  EXPECT_NEAR(integ.state()[0] / std::sqrt(1e-6 + 2e8), 1., 1e-4);
}

TEST(CreepIntegrator, DenseOutputIsAccurate)
{
  CreepIntegrator::Parameters s;
  s.relative_tolerance = 1e-8;
  CreepIntegrator integ([](double, const std::vector<double> &y, std::vector<double> &f) { f[0] = -y[0]; }, s);
  integ.initialize(0., {1.});
  integ.step(0.5);
  const double tm = 0.5 * (integ.previous_time() + integ.time());
  EXPECT_NEAR(integ.interpolate(tm)[0], std::exp(-tm), 1e-6);
  EXPECT_EQ(integ.interpolate(integ.time())[0], integ.state()[0]);
}

TEST(CreepIntegrator, StagesSeeTheirTimes)
{
  // y' = t (a rate that depends on time only, as a prescribed strain rate makes it): the
  // third-order pair is exact for it, so y = t^2 / 2 at every accepted step, which it is only
  // if each stage is evaluated at its own time t + c h (a stage at t would give y = 0).
  CreepIntegrator::Parameters s;
  s.relative_tolerance = 1e-6;
  s.absolute_tolerance = 1e-9;
  CreepIntegrator integ([](double t, const std::vector<double> &, std::vector<double> &f) { f[0] = t; }, s);
  integ.initialize(1., {0.5});
  while (integ.time() < 100.)
    {
      integ.step(100.);
      const double t = integ.time();
      EXPECT_NEAR(integ.state()[0], 0.5 * t * t, 1e-12 * t * t) << t;
    }
  EXPECT_EQ(integ.time(), 100.);
}

TEST(CreepIntegrator, FailingRateIsReported)
{
  CreepIntegrator::Parameters s;
  CreepIntegrator integ(
    [](double, const std::vector<double> &y, std::vector<double> &f) {
      if (y[0] > 1.5) throw ConvergenceError("equilibrium failed");
      f[0] = 1.;
    },
    s);
  integ.initialize(0., {1.});
  EXPECT_THROW(while (true) integ.step(), ConvergenceError);
  EXPECT_THROW(CreepIntegrator([](double, const std::vector<double> &, std::vector<double> &) {},
                               CreepIntegrator::Parameters{-1., 1e-12, 0., 1e30, 50}),
               InputError);
}
