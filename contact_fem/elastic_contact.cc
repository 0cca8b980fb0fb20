#include "elastic_contact.h"

#include "surface_profile.h"

#include "../common/input_error.h"

#include <deal.II/base/timer.h>

namespace pscreep
{
  namespace contact_fem
  {
    ElasticContact::ElasticContact(const ContactGeometry &g, const Material &m, const MeshParameters &mp,
                                   const ContactSolverParameters &s)
        : geometry(g), material(m), mesh(mp), solver(s)
    {
      geometry.validate();
      material.validate();
    }

    ElasticContact::~ElasticContact() = default;

    ElasticLoadResult ElasticContact::solve_force(double force)
    {
      require_positive("Elastic/Loads (normal force N)", force, "N");
      return solve(true, force);
    }

    ElasticLoadResult ElasticContact::solve_approach(double approach)
    {
      require_positive("Elastic/Loads (approach Delta h)", approach, "m");
      return solve(false, approach);
    }

    ElasticLoadResult ElasticContact::solve(bool force_control, double value)
    {
      const double R = geometry.grain_radius;
      const ContactState estimate =
        force_control ? digby_from_force(geometry, material, value) : digby_from_approach(geometry, material, value);
      if (estimate.radius > 0.5 * R)
        throw InputError("the load gives a contact radius a ~ " + std::to_string(estimate.radius) +
                         " m > 0.5 R: outside small-strain contact theory; reduce the load");
      const MeshRefinement settings = mesh.for_contact_radius(R, estimate.radius);
      // Rebuild the grain only when the expected contact radius asks for another mesh.
      if (!grain || std::abs(grain->mesh_refinement().zone_radius - settings.zone_radius) > 1e-12 * R)
        {
          grain = std::make_unique<ElasticGrain>(mesh.body_radius_factor * R, material.youngs_modulus,
                                                 material.poisson_ratio, settings);
          grain->run();
        }
      ElasticLoadResult res;
      res.setup_seconds = grain->setup_seconds + grain->factorization_seconds + grain->compliance_seconds;
      dealii::Timer timer;
      const SurfaceContact contact(*grain, solver);
      const std::vector<double> z = flat_profile(*grain, R, geometry.initial_flat_radius);
      const double factor = geometry.approach_factor();
      last_state = force_control ? contact.solve_force(z, value) : contact.solve_approach(z, value / factor);
      res.solve_seconds = timer.wall_time();

      const SurfaceContactState &s = last_state;
      res.force = s.force;
      res.grain_approach = s.approach;
      res.approach = factor * s.approach;
      res.contact_radius = s.radius;
      res.max_stress = s.max_stress();
      res.mean_stress = s.mean_stress();
      res.pressure_integral = contact.pressure_integral(s);
      res.digby = digby_from_force(geometry, material, res.force);
      res.digby_force_at_approach = digby_from_approach(geometry, material, res.approach).force;
      res.active_set_iterations = s.iterations;
      res.complementarity_residual = s.complementarity_residual;
      res.r = grain->node_radii();
      res.sigma_n = s.pressure;
      res.gap = s.gap;
      res.profile = z;
      res.n_cells = grain->n_cells();
      res.n_dofs = grain->n_dofs();
      res.n_surface_nodes = res.r.size();
      return res;
    }

    void ElasticContact::output_results(const std::string &vtu_file) const
    {
      if (grain) grain->output_results(last_state.nodal_force, last_state.approach, vtu_file);
    }
  }  // namespace contact_fem
}  // namespace pscreep
