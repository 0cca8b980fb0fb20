// The creep exponents of one run: power-law fits of eps ~ t^xi, d eps/dt ~ t^-a and
// d eps/dt ~ eps^-b in an early and a late window, with the paper's consistency checks
// a = 1 - xi and b = (1 - xi)/xi.
//
// Window rule (no hand-picking): early = from the time the strain reaches
// `early_strains[0]` (0.1 %; the first state if it starts above) to the time it reaches
// `early_strains[1]` (1 %); late = the last `late_decades` (1) decades of time of the run, or
// (after_crossover) from `crossover_factor` times the early-late crossover time to its end.
// Both are ratios of times or strains, so they are invariant to a global rate factor.
// The fits are least squares on the smoothed curve at 20 log-uniform times per decade; a
// window needs >= 5 of them (0.2 decade), else the fit is marked not available.
// Uncertainty of an exponent: the larger of the slope's standard error and half the
// difference between the slopes fitted on the two halves of the window (the departure from a
// single power law inside the window, usually the larger one).
#pragma once

#include "smooth_creep_curve.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

namespace pscreep::analysis
{
  struct ExponentWindowParameters
  {
    double early_strain_begin = 1e-3, early_strain_end = 1e-2;
    /// last_decades: the late window is the last `late_decades` of the run. after_crossover:
    /// it starts `crossover_factor` times after the crossover time t_x, where the early power
    /// law meets the late one of the last decades (the paper's late regime starts about a
    /// decade after its early one ends).
    enum class LateWindow
    {
      last_decades,
      after_crossover
    } late_window = LateWindow::last_decades;
    double late_decades = 1.;
    double crossover_factor = 3.;
    unsigned int points_per_decade = 20;
  };

  struct ExponentFit
  {
    bool available = false;
    std::string note;  // why not available
    double value = 0., uncertainty = 0.;
    double intercept = 0.;                  // of the fitted line (xi: ln eps at t = 1 s)
    double time_begin = 0., time_end = 0.;  // s
    std::size_t points = 0;
  };

  struct WindowExponents
  {
    ExponentFit xi, a, b;
    /// a - (1 - xi) and b - (1 - xi)/xi with their propagated uncertainties.
    double a_check = 0., a_check_uncertainty = 0., b_check = 0., b_check_uncertainty = 0.;
    nlohmann::json to_json() const;
  };

  struct CreepExponents
  {
    WindowExponents early, late;
    double crossover_time = NAN;  // s: t_x (after_crossover windows only)
    nlohmann::json to_json() const;
  };

  CreepExponents fit_creep_exponents(const SmoothCreepCurve &curve, const ExponentWindowParameters &settings);
}  // namespace pscreep::analysis
