// The frictionless unilateral (Signorini) contact of the grain with the plane z = 0, reduced
// to the candidate surface nodes through the surface compliance C of the ElasticGrain:
//
//   gap_i = z_s(r_i) - d + (C f)_i >= 0,   f_i >= 0,   f_i gap_i = 0,   sum_i f_i = N,
//
// with z_s the profile of the lower surface (height above its lowest point, data: sphere,
// sphere with a flat, dissolved surface), f the upward nodal contact forces and d the rigid
// approach of the grain (mid-plane displacement). Solved by a primal-dual active set method
// (semismooth Newton, as in deal.II step-41): each iteration is one dense SPD solve on the
// active nodes. Force control (given N, find d) or approach control (given d, find N).
#pragma once

#include "elastic_grain.h"

#include <vector>

namespace pscreep
{
  namespace contact_fem
  {
    struct ContactSolverParameters
    {
      unsigned int max_iterations = 60;
    };

    struct SurfaceContactState
    {
      double force = 0.;                // N, N
      double approach = 0.;             // rigid approach d of the grain (mid-plane displacement), m
      double radius = 0.;               // contact radius a (gap opens), m
      unsigned int last_active = 0;     // index of the outermost node in contact
      std::vector<double> nodal_force;  // N
      std::vector<double> pressure;     // sigma_n = f_i / area_i, Pa
      std::vector<double> gap;          // m
      std::vector<char> active;
      unsigned int iterations = 0;           // active-set iterations
      double force_residual = 0.;            // |sum f - N| / N
      double complementarity_residual = 0.;  // max violation of f >= 0, gap >= 0 (relative)

      double mean_stress() const;  // N / (pi a^2), Pa
      double max_stress() const;   // Pa
    };

    class SurfaceContact
    {
    public:
      SurfaceContact(const ElasticGrain &grain, const ContactSolverParameters &settings = {});

      /// Force control. `guess` (e.g. the previous time step) seeds the active set.
      SurfaceContactState solve_force(const std::vector<double> &profile, double force,
                                      const SurfaceContactState *guess = nullptr) const;
      /// Approach control (d > 0).
      SurfaceContactState solve_approach(const std::vector<double> &profile, double approach,
                                         const SurfaceContactState *guess = nullptr) const;

      /// Integral of the piecewise-linear sigma_n(r) (0 at r = a) over the disc, N: the check
      /// of the pressure profile against the applied force.
      double pressure_integral(const SurfaceContactState &s) const;

      const ElasticGrain &grain() const { return elastic_grain; }

    private:
      SurfaceContactState solve(const std::vector<double> &profile, bool force_control, double value,
                                const SurfaceContactState *guess) const;
      void finish_state(const std::vector<double> &profile, SurfaceContactState &s) const;

      const ElasticGrain &elastic_grain;
      const ContactSolverParameters settings;
    };
  }  // namespace contact_fem
}  // namespace pscreep
