// FIRE, the fast inertial relaxation engine (Bitzek et al. 2006, with the FIRE 2.0 mixing and
// restart of Guénolé et al. 2020), for the loose and rearranging states of a pack: jamming and
// the first loading of a just-jammed pack. There the energy landscape is long, flat and
// non-convex, so Newton spends hundreds of iterations; FIRE costs one contact evaluation per
// iteration and follows the rearrangement. The equilibrium solver lets it bring the
// unbalanced force down to a modest level and then finishes with Newton.
//
// Dynamics: each sphere has a mass equal to the sum of its contact stiffnesses (a diagonal
// preconditioner, Yade's "density scaling"), so one unit of pseudo-time resolves the stiffest
// contacts; under stress control the box log-strain eps = ln L is one more coordinate (the
// spheres move affinely with it, so walls never sweep through them), driven by the
// difference between the internal and the confining pressure.
#pragma once

#include "pack_energy.h"

namespace pscreep
{
  class SolveProgress;
}  // namespace pscreep

namespace pscreep::aggregate_dem
{
  struct FireParameters
  {
    double dt_start = 0.1, dt_max = 0.7, dt_min = 0.002;  // pseudo-time, in 1/sqrt(k/m) units
    unsigned int delay = 20;                              // steps before dt may grow
    double dt_grow = 1.1, dt_shrink = 0.5;
    double alpha_start = 0.25, alpha_shrink = 0.99;
    double mass_floor = 1e-3;  // least mass, relative to the stiffest sphere seen
    double max_move = 0.02;    // largest move of a sphere per iteration, in min radii
  };

  struct FireReport
  {
    unsigned int iterations = 0;
    double max_unbalanced_force = 0., box_force_residual = 0.;  // N
    bool converged = false;
  };

  /// Relaxes `pack` (and, under stress control, its box side) until the unbalanced force of
  /// every sphere and of the box is below `force_target` (N), or `max_iterations` are spent.
  /// A long relaxation reports its residuals to `progress`, if given.
  FireReport fire_relax(PackEnergy &energy, SpherePack &pack, const ContactMemoryMap &memory, bool stress, double p_c,
                        double force_target, unsigned int max_iterations,
                        const FireParameters &settings = FireParameters(), SolveProgress *progress = nullptr);
}  // namespace pscreep::aggregate_dem
