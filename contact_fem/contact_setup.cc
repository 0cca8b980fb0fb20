#include "contact_setup.h"

#include "../common/input_error.h"
#include "../common/parameters.h"

#include <deal.II/base/parameter_handler.h>

#include <cmath>

namespace pscreep
{
  namespace contact_fem
  {
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;
    using dealii::Patterns::Selection;

    void ContactGeometry::declare_parameters(dealii::ParameterHandler &prm)
    {
      const ContactGeometry d;
      prm.enter_subsection("Contact geometry");
      declare_entry(prm, "Grain radius", d.grain_radius, Double(0.), "m",
                    "Radius R of the modelled grain (for two unequal grains: their equivalent radius r_ij).");
      declare_entry(prm, "Contact family", "grain-grain", Selection("grain-grain|grain-wall"), "-",
                    "grain-grain: two identical grains, the plane is their symmetry plane (Delta h = 2 d, "
                    "each grain dissolves half); grain-wall: a grain on a rigid insoluble wall (Delta h = d).");
      declare_entry(prm, "Initial flat radius", d.initial_flat_radius, Double(0.), "m",
                    "Radius a0 of the flat truncating the sphere at zero load (0: Hertz).");
      prm.leave_subsection();
    }

    void ContactGeometry::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Contact geometry");
      grain_radius = prm.get_double("Grain radius");
      family = parse_family("Contact geometry/Contact family", prm.get("Contact family"));
      initial_flat_radius = prm.get_double("Initial flat radius");
      prm.leave_subsection();
      validate();
    }

    void ContactGeometry::validate() const
    {
      require_positive("Contact geometry/Grain radius", grain_radius, "m");
      if (!(initial_flat_radius >= 0. && initial_flat_radius < 0.6 * grain_radius))
        throw_out_of_range("Contact geometry/Initial flat radius", initial_flat_radius,
                           "in [0, 0.6 R) with R = " + std::to_string(grain_radius) +
                             " m (a0 >= R is not a truncated sphere; beyond 0.6 R small strain is doubtful)");
    }

    MeshSettings MeshParameters::for_contact_radius(double R, double a) const
    {
      MeshSettings m;
      m.global_refinements = global_refinements;
      m.zone_radius = std::min(zone_radius_factor * a, 0.8 * R);
      m.surface_element_size = a / elements_per_contact_radius;
      m.grading = grading;
      return m;
    }

    void MeshParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      const MeshParameters d;
      prm.enter_subsection("Mesh");
      declare_entry(prm, "Global refinements", std::to_string(d.global_refinements), Integer(0, 6), "-",
                    "Uniform refinements of the coarse quarter-disc mesh of the half grain.");
      declare_entry(prm, "Elements per contact radius", d.elements_per_contact_radius, Double(4.), "-",
                    "Surface element size h = a / this number in the contact zone (a: expected contact radius).");
      declare_entry(prm, "Zone radius factor", d.zone_radius_factor, Double(1.1, 4.), "-",
                    "The refined zone of candidate contact nodes is r <= this factor times a.");
      declare_entry(prm, "Grading", d.grading, Double(0.05, 2.), "-",
                    "Element size grows as h + grading * distance from the contact zone.");
      declare_entry(prm, "Body radius factor", d.body_radius_factor, Double(1., 1000.), "-",
                    "Radius of the elastic body / R: 1 = the grain (default); >> 1 approximates the "
                    "half-space of Hertz theory (verification), the profile stays the sphere R.");
      prm.leave_subsection();
    }

    void MeshParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Mesh");
      global_refinements = prm.get_integer("Global refinements");
      elements_per_contact_radius = prm.get_double("Elements per contact radius");
      zone_radius_factor = prm.get_double("Zone radius factor");
      grading = prm.get_double("Grading");
      body_radius_factor = prm.get_double("Body radius factor");
      prm.leave_subsection();
    }

    void declare_contact_solver_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Contact solver");
      declare_entry(prm, "Maximum active-set iterations", "60", Integer(1, 10000), "-",
                    "Primal-dual active-set iterations allowed per contact solve.");
      prm.leave_subsection();
    }

    ContactSolverSettings parse_contact_solver_parameters(dealii::ParameterHandler &prm)
    {
      ContactSolverSettings s;
      prm.enter_subsection("Contact solver");
      s.max_iterations = prm.get_integer("Maximum active-set iterations");
      prm.leave_subsection();
      return s;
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
