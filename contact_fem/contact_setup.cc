#include "contact_setup.h"

#include "../common/input_error.h"
#include "../common/parameters.h"
#include "../common/physical_ranges.h"

#include <deal.II/base/parameter_handler.h>

#include <cmath>

namespace pscreep
{
  namespace contact_fem
  {
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;

    void ContactGeometry::add_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Contact geometry");
      add_parameter(prm, "Grain radius", grain_radius, "m",
                    "Radius R of the modelled grain (for two unequal grains: their equivalent radius r_ij).",
                    Double(0.));
      add_parameter(prm, "Contact family", family,
                    {{"grain-grain", ContactFamily::grain_grain}, {"grain-wall", ContactFamily::grain_wall}}, "-",
                    "grain-grain: two identical grains, the plane is their symmetry plane (Delta h = 2 d, "
                    "each grain dissolves half); grain-wall: a grain on a rigid insoluble wall (Delta h = d).");
      add_parameter(prm, "Initial flat radius", initial_flat_radius, "m",
                    "Radius a0 of the flat truncating the sphere at zero load (0: Hertz).", Double(0.));
      prm.leave_subsection();
    }

    void ContactGeometry::validate() const
    {
      require_positive("Contact geometry/Grain radius", grain_radius, "m");
      if (!(initial_flat_radius >= 0. && initial_flat_radius < 0.6 * grain_radius))
        throw_out_of_range("Contact geometry/Initial flat radius", initial_flat_radius,
                           "in [0, 0.6 R) with R = " + std::to_string(grain_radius) +
                             " m (a0 >= R is not a truncated sphere; beyond 0.6 R small strain is doubtful)");
    }

    MeshRefinement MeshParameters::for_contact_radius(double R, double a) const
    {
      MeshRefinement m;
      m.global_refinements = global_refinements;
      m.zone_radius = std::min(zone_radius_factor * a, 0.8 * R);
      m.surface_element_size = a / elements_per_contact_radius;
      m.grading = grading;
      return m;
    }

    void MeshParameters::require_memory_fits() const
    {
      const double surface_nodes = 2. * zone_radius_factor * elements_per_contact_radius;
      require_memory("Mesh/Elements per contact radius", elements_per_contact_radius,
                     2e8 + 24. * surface_nodes * surface_nodes);
    }

    void MeshParameters::add_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Mesh");
      add_parameter(prm, "Global refinements", global_refinements, "-",
                    "Uniform refinements of the coarse quarter-disc mesh of the half grain.", Integer(0, 6));
      add_parameter(prm, "Elements per contact radius", elements_per_contact_radius, "-",
                    "Surface element size h = a / this number in the contact zone (a: expected contact radius).",
                    Double(4.));
      add_parameter(prm, "Zone radius factor", zone_radius_factor, "-",
                    "The refined zone of candidate contact nodes is r <= this factor times a.", Double(1.1, 4.));
      add_parameter(prm, "Grading", grading, "-", "Element size grows as h + grading * distance from the contact zone.",
                    Double(0.05, 2.));
      add_parameter(prm, "Body radius factor", body_radius_factor, "-",
                    "Radius of the elastic body / R: 1 = the grain (default); >> 1 approximates the "
                    "half-space of Hertz theory (verification), the profile stays the sphere R.",
                    Double(1., 1000.));
      add_parameter(prm, "Follow dissolved surface", follow_dissolved_surface, "-",
                    "Evolution: the elastic body is the dissolved grain (its mesh follows the dissolved surface, "
                    "and the stiffness and surface compliance are recomputed) instead of the undissolved sphere.");
      add_parameter(prm, "Surface update", surface_update, "a^2/R",
                    "With 'Follow dissolved surface': the compliance is recomputed after a step once the "
                    "dissolved thickness changed by more than this, anywhere, since the last update.",
                    Double(1e-4, 1.));
      prm.leave_subsection();
    }

    void add_contact_solver_parameters(dealii::ParameterHandler &prm, ContactSolverParameters &s)
    {
      prm.enter_subsection("Contact solver");
      add_parameter(prm, "Maximum active-set iterations", s.max_iterations, "-",
                    "Primal-dual active-set iterations allowed per contact solve.", Integer(1, 10000));
      prm.leave_subsection();
    }

    ContactState digby_from_force(const ContactGeometry &g, const Material &m, double N, const NormalContactLaw &law)
    {
      return law.state_from_force(g.contact_modulus(m), g.equivalent_radius(), g.initial_flat_radius, N);
    }

    ContactState digby_from_approach(const ContactGeometry &g, const Material &m, double dh,
                                     const NormalContactLaw &law)
    {
      return law.state_from_approach(g.contact_modulus(m), g.equivalent_radius(), g.initial_flat_radius, dh);
    }
  }  // namespace contact_fem
}  // namespace pscreep
