// The time-step controller of the contact evolution: acceptance thresholds, the deadbeat
// increment bound, the growth limit and no growth after a rejection, the contraction bound
// with its memory of the stiffest recent attempt, the predicted retry after a rejection,
// Gustafsson's PI error factor, and the checkpoint state (same state, same next step).
#include "../../contact_fem/step_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace pscreep::contact_fem;

namespace
{
  StepMeasurement converged(double increment_ratio, double error_ratio, double contraction)
  {
    StepMeasurement m;
    m.converged = true;
    m.increment_ratio = increment_ratio;
    m.error_ratio = error_ratio;
    m.contraction = contraction;
    return m;
  }
}  // namespace

TEST(StepController, Acceptance)
{
  EXPECT_TRUE(StepController::acceptable(converged(1.5, 1., 0.9)));
  EXPECT_FALSE(StepController::acceptable(converged(1.51, 0.1, 0.1)));
  EXPECT_FALSE(StepController::acceptable(converged(0.5, 1.01, 0.1)));
  StepMeasurement diverged;
  diverged.contraction = 1.3;
  EXPECT_FALSE(StepController::acceptable(diverged));
}

TEST(StepController, IncrementBoundIsDeadbeatWithinTheGrowthLimit)
{
  StepController c;
  // Increment at 0.6 of its bound, error and contraction far below theirs: 0.9 / 0.6 = 1.5.
  EXPECT_NEAR(c.after_accept(2., 2., converged(0.6, 1e-6, 1e-4)), 3., 1e-12);
  // At 0.3 the deadbeat factor 3 is cut to the growth limit 2.
  EXPECT_NEAR(c.after_accept(3., 3., converged(0.3, 1e-6, 1e-4)), 6., 1e-12);
  // A step shortened to hit an output time grows from the step it was cut from.
  EXPECT_NEAR(c.after_accept(0.1, 4., converged(0.01, 1e-6, 1e-6)), 8., 1e-12);
}

TEST(StepController, ContractionBoundRemembersTheStiffestRecentAttempt)
{
  StepController c;
  // rho = 0.2 at dt = 1: C = 0.2 /s, the target 0.4 allows dt = 2.
  EXPECT_NEAR(c.after_accept(1., 1., converged(0.01, 1e-6, 0.2)), 2., 1e-12);
  // A step with no active-set change measures C = 0.02 /s; the bound keeps C = 0.2 /s.
  EXPECT_NEAR(c.after_accept(2., 2., converged(0.01, 1e-6, 0.04)), 2., 1e-12);
  // After stiffness_memory attempts the stiff one is forgotten: 0.4 / (0.02 x 2) = 10, growth 2.
  for (unsigned int k = 1; k < StepController::stiffness_memory; ++k)
    c.after_accept(2., 2., converged(0.01, 1e-6, 0.04));
  EXPECT_NEAR(c.after_accept(2., 2., converged(0.01, 1e-6, 0.04)), 4., 1e-12);
}

TEST(StepController, RetryIsPredictedAndDoesNotGrowAfterwards)
{
  StepController c;
  // The fixed point diverged with rho = 1.6 at dt = 10 (C = 0.16 /s): retry at 0.4 / 0.16 = 2.5.
  StepMeasurement diverged;
  diverged.diverging = true;
  diverged.contraction = 1.6;
  EXPECT_NEAR(c.after_reject(10., diverged), 2.5, 1e-12);
  // Error 4 x the tolerance (order 2): sqrt(0.9 / 4) = 0.474 of the step.
  EXPECT_NEAR(c.after_reject(2.5, converged(0.5, 4., 0.)), 2.5 * std::sqrt(0.9 / 4.), 1e-12);
  // Too large an increment: 0.9 / 3 = 0.3 of the step.
  EXPECT_NEAR(c.after_reject(1., converged(3., 0.1, 0.)), 0.3, 1e-12);
  // No measure at all (a solver failed): a quarter; the factor never falls below 0.1.
  EXPECT_NEAR(c.after_reject(1., StepMeasurement()), 0.25, 1e-12);
  diverged.contraction = 100.;
  EXPECT_NEAR(c.after_reject(1., diverged), 0.1, 1e-12);
  // The accepted step right after a rejection does not grow, however small its ratios.
  StepController d;
  d.after_reject(1., converged(3., 0.1, 0.));
  EXPECT_NEAR(d.after_accept(0.3, 0.3, converged(0.01, 1e-6, 1e-6)), 0.3, 1e-12);
  EXPECT_NEAR(d.after_accept(0.3, 0.3, converged(0.01, 1e-6, 1e-6)), 0.6, 1e-12);
}

TEST(StepController, PiErrorFactor)
{
  StepController c;
  // Error at its tolerance twice in a row: (0.9 / 1)^0.15 (Gustafsson, order 2).
  c.after_accept(1., 1., converged(0.01, 1., 0.));
  EXPECT_NEAR(c.after_accept(1., 1., converged(0.01, 1., 0.)), std::pow(0.9, 0.15), 1e-12);
  // A rising error is damped by the proportional part: (0.9 / 1)^0.15 (0.5 / 1)^0.2.
  StepController d;
  d.after_accept(1., 1., converged(0.01, 0.5, 0.));
  EXPECT_NEAR(d.after_accept(1., 1., converged(0.01, 1., 0.)), std::pow(0.9, 0.15) * std::pow(0.5, 0.2), 1e-12);
}

TEST(StepController, StateRoundTrip)
{
  StepController a;
  a.after_accept(1., 1., converged(0.5, 0.3, 0.3));
  a.after_reject(2., converged(2., 0.3, 0.5));
  StepController b;
  b.set_state(a.state());
  EXPECT_EQ(a.state(), b.state());
  const StepMeasurement m = converged(0.4, 0.2, 0.25);
  EXPECT_EQ(a.after_accept(1.5, 1.5, m), b.after_accept(1.5, 1.5, m));
  EXPECT_THROW(b.set_state({1., 0.}), std::invalid_argument);
}
