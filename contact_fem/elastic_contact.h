// One elastic contact solve (part 1): a mesh refined for the expected contact radius
// (Digby's estimate), the surface compliance, and a force- or approach-controlled active-set
// solve, mapped to the contact family (Delta h of the pair or of the grain on a wall).
#pragma once

#include "contact_setup.h"

#include <memory>
#include <vector>

namespace pscreep
{
  namespace contact_fem
  {
    struct ElasticLoadResult
    {
      double force = 0.;                    // N, N
      double approach = 0.;                 // Delta h of the contact family, m
      double grain_approach = 0.;           // d, rigid approach of the modelled grain, m
      double contact_radius = 0.;           // a, m
      double max_stress = 0.;               // max sigma_n, Pa
      double mean_stress = 0.;              // N / (pi a^2), Pa
      double pressure_integral = 0.;        // integral of sigma_n(r) over the disc, N (check against N)
      ContactState digby;                   // eqs. 5-6 at the same force
      double digby_force_at_approach = 0.;  // eq. 5 at the FEM approach, N
      unsigned int active_set_iterations = 0;
      double complementarity_residual = 0.;
      std::vector<double> r, sigma_n, gap, profile;  // m, Pa, m, m at the candidate nodes
      unsigned int n_cells = 0, n_dofs = 0, n_surface_nodes = 0;
      double setup_seconds = 0., solve_seconds = 0.;
    };

    class ElasticContact
    {
    public:
      ElasticContact(const ContactGeometry &geometry, const Material &material, const MeshParameters &mesh,
                     const ContactSolverParameters &solver);
      ~ElasticContact();

      ElasticLoadResult solve_force(double force);
      /// `approach` is Delta h of the contact family (> 0).
      ElasticLoadResult solve_approach(double approach);
      /// VTU of the last solve.
      void output_results(const std::string &vtu_file) const;

    private:
      ElasticLoadResult solve(bool force_control, double value);

      const ContactGeometry geometry;
      const Material material;
      const MeshParameters mesh;
      const ContactSolverParameters solver;
      std::unique_ptr<ElasticGrain> grain;
      SurfaceContactState last_state;
    };
  }  // namespace contact_fem
}  // namespace pscreep
