// The eq. 7 fit: exact recovery from eq. 7 data, and standard errors that match the scatter
// of the estimates over many noisy synthetic data sets.
#include "../../calibration/eq7_fit.h"
#include "../../laws/eq7_rate_law.h"
#include "../../common/input_error.h"
#include "../../common/rate_law.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace pscreep;
using namespace pscreep::laws;
using namespace pscreep::calibration;

namespace
{
  // Contacts spanning both regimes: T = 773/873 K, f_r = 1 and 1e-3, a from 2 to 25 um.
  std::vector<RateSample> synthetic(const Eq7RateLaw &law, double noise, std::mt19937 &rng)
  {
    const Material quartz;
    std::normal_distribution<double> gauss(0., noise);
    std::vector<RateSample> out;
    for (double T : {773., 873.})
      for (double fr : {1., 1e-3})
        for (double N : {0.1, 0.5})
          for (int i = 0; i < 15; ++i)
            {
              RateSample s;
              s.kinetics = quartz.kinetics(T, fr);
              s.force = N;
              s.radius = 2e-6 * std::pow(12.5, i / 14.);
              s.rate = law.convergence_rate(s.kinetics, N, s.radius) * std::exp(noise > 0. ? gauss(rng) : 0.);
              out.push_back(s);
            }
    return out;
  }
}  // namespace

TEST(Eq7Fit, RecoversKnownCoefficientsTo1e6)
{
  std::mt19937 rng(1);
  const Eq7RateLaw truth(1.37, 0.0712);
  const Eq7FitResult r = fit_eq7(synthetic(truth, 0., rng), Eq7FitParameters());
  EXPECT_NEAR(r.alpha / 1.37, 1., 1e-6);
  EXPECT_NEAR(r.beta / 0.0712, 1., 1e-6);
  EXPECT_LT(r.max_abs_residual, 1e-8);
}

TEST(Eq7Fit, RecoversTheTransitionExponent)
{
  std::mt19937 rng(2);
  const Eq7RateLaw truth(0.8, 0.2, 1., 1.6);
  Eq7FitParameters s;
  s.fit_transition_exponent = true;
  const Eq7FitResult r = fit_eq7(synthetic(truth, 0., rng), s);
  EXPECT_NEAR(r.alpha / 0.8, 1., 1e-6);
  EXPECT_NEAR(r.beta / 0.2, 1., 1e-6);
  EXPECT_NEAR(r.transition_exponent / 1.6, 1., 1e-6);
}

TEST(Eq7Fit, StandardErrorsMatchTheScatterOfNoisyFits)
{
  // 200 data sets with 5% log-normal noise: the empirical standard deviation of the estimates
  // and the mean reported standard error agree to within 20% (sampling error of a standard
  // deviation from 200 draws is ~5%), and the estimates are unbiased to 3 standard errors of the mean.
  std::mt19937 rng(3);
  const Eq7RateLaw truth(1.2, 0.1);
  const int trials = 200;
  double sa = 0., saa = 0., sb = 0., sbb = 0., ea = 0., eb = 0., s_rms = 0.;
  for (int k = 0; k < trials; ++k)
    {
      const Eq7FitResult r = fit_eq7(synthetic(truth, 0.05, rng), Eq7FitParameters());
      sa += r.alpha, saa += r.alpha * r.alpha, sb += r.beta, sbb += r.beta * r.beta;
      ea += r.alpha_error, eb += r.beta_error, s_rms += r.rms_residual;
    }
  const double ma = sa / trials, mb = sb / trials;
  const double sd_a = std::sqrt(saa / trials - ma * ma), sd_b = std::sqrt(sbb / trials - mb * mb);
  EXPECT_NEAR(ea / trials / sd_a, 1., 0.2) << "alpha: reported " << ea / trials << " scatter " << sd_a;
  EXPECT_NEAR(eb / trials / sd_b, 1., 0.2) << "beta: reported " << eb / trials << " scatter " << sd_b;
  EXPECT_LT(std::abs(ma - 1.2), 3. * sd_a / std::sqrt(trials) + 1e-3 * 1.2);
  EXPECT_LT(std::abs(mb - 0.1), 3. * sd_b / std::sqrt(trials) + 1e-3 * 0.1);
  EXPECT_NEAR(s_rms / trials, 0.05, 0.005);
}

TEST(Eq7Fit, BadDataIsAnInputError)
{
  std::mt19937 rng(4);
  auto data = synthetic(Eq7RateLaw(), 0., rng);
  data.resize(2);
  EXPECT_THROW(fit_eq7(data, Eq7FitParameters()), InputError);
  data = synthetic(Eq7RateLaw(), 0., rng);
  data[3].rate = 0.;
  EXPECT_THROW(fit_eq7(data, Eq7FitParameters()), InputError);
}
