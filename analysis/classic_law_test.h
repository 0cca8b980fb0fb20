// The test of the classic aggregate law on one run. Eq. 9 (rate ~ exp(q phi) at fixed p_c, T,
// d) predicts ln(d eps/dt) linear in phi; integrated with the porosity relation of Fitzenz
// et al. (2007), -d phi/dt = 3 d eps/dt, it predicts 1/(d eps/dt) = 3 q t + const (eq. 11),
// linear in t. Both lines are fitted by least squares on the smoothed curve at
// `points` (200) times uniform in t, from the time the strain reaches `from_strain` (0.5 %,
// past the loading transient) to the end of the run; goodness of fit: R^2 and rms residual
// (of ln rate, and of 1/rate relative to its mean). A run without porosity (1-D chains) has
// the eq. 9 fit marked not available; the 1/rate test needs the rate only.
#pragma once

#include "smooth_creep_curve.h"

#include <nlohmann/json.hpp>

#include <string>

namespace pscreep::analysis
{
  struct ClassicLawParameters
  {
    double from_strain = 5e-3;
    unsigned int points = 200;
  };

  struct ClassicFit
  {
    bool available = false;
    std::string note;
    double slope = 0., intercept = 0., r_squared = 0., rms_residual = 0.;
  };

  struct ClassicLawTest
  {
    ClassicFit log_rate_vs_porosity;  // slope = q (1), intercept = ln rate at phi = 0
    ClassicFit inverse_rate_vs_time;  // slope [1] (= 3 q under eq. 9), intercept [s]; rms relative
    nlohmann::json to_json() const;
  };

  ClassicLawTest test_classic_law(const SmoothCreepCurve &curve, const ClassicLawParameters &settings);
}  // namespace pscreep::analysis
