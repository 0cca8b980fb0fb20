// The parameters shared by the elastic and the evolution modes of `pscreep contact`: the
// contact geometry (grain, family, flat), the mesh refinement rules and the contact solver.
// Each struct declares and parses its own section of the input file.
#pragma once

#include "elastic_grain.h"
#include "surface_contact.h"

#include "../common/contact_family.h"
#include "../common/contact_law.h"
#include "../common/material.h"

#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace pscreep
{
  namespace contact_fem
  {
    /// The FEM models one grain of the contact family (common/contact_family.h):
    /// (a) two identical grains of radius R: the plane is their symmetry plane, Delta h of
    /// the pair = 2 d; each grain dissolves half.
    /// (b) a grain on a rigid insoluble wall: Delta h = d; the grain dissolves all.
    /// (d = rigid approach of the modelled grain.)
    struct ContactGeometry
    {
      double grain_radius = 40e-6;  // R, m (for unequal grains: the equivalent pair radius r_ij)
      ContactFamily family = ContactFamily::grain_grain;
      double initial_flat_radius = 0.;  // a0, m (0: Hertz)

      /// Delta h of the contact = approach_factor() * d.
      double approach_factor() const { return family == ContactFamily::grain_grain ? 2. : 1.; }
      /// Share of the dissolved thickness taken from the modelled grain.
      double dissolution_share() const { return family == ContactFamily::grain_grain ? 0.5 : 1.; }
      FamilyContact contact() const { return FamilyContact::identical_grains(family, grain_radius); }
      double equivalent_radius() const { return contact().equivalent_radius(); }                // r_ij, m
      double contact_modulus(const Material &m) const { return contact().contact_modulus(m); }  // E*, Pa
      std::string family_name() const { return pscreep::family_name(family); }

      /// Section "Contact geometry", bound to the members (common/parameters.h).
      void add_parameters(dealii::ParameterHandler &prm);
      void validate() const;
    };

    /// How the mesh is refined for a contact of (expected) radius a.
    struct MeshParameters
    {
      unsigned int global_refinements = 2;
      double elements_per_contact_radius = 50.;
      double zone_radius_factor = 1.6;  // candidate zone = factor * a
      double grading = 0.15;
      double body_radius_factor = 1.;  // elastic body radius / R (>> 1: half-space verification)
      // The compliance of the dissolved grain instead of the undissolved sphere's: the mesh
      // follows the dissolved surface, updated whenever it moved by `surface_update` a^2/R.
      bool follow_dissolved_surface = false;
      double surface_update = 0.05;

      MeshRefinement for_contact_radius(double grain_radius, double contact_radius) const;
      /// Refuses (InputError, the figure and the machine's) a mesh whose estimated memory
      /// exceeds the physical memory: the dense surface compliance of the zone's
      /// 2 x zone_radius_factor x elements_per_contact_radius Q2 surface nodes dominates, about
      /// 24 (that number)^2 bytes (measured: 0.52 GB at 1600 elements per contact radius).
      void require_memory_fits() const;

      /// Section "Mesh".
      void add_parameters(dealii::ParameterHandler &prm);
    };

    /// Section "Contact solver", bound to `settings`.
    void add_contact_solver_parameters(dealii::ParameterHandler &prm, ContactSolverParameters &settings);

    /// The analytic contact law's prediction (Digby, eqs. 5-6, by default) for the contact
    /// family at force N, or at approach Delta h.
    ContactState digby_from_force(const ContactGeometry &g, const Material &m, double N,
                                  const NormalContactLaw &law = default_contact_law());
    ContactState digby_from_approach(const ContactGeometry &g, const Material &m, double delta_h,
                                     const NormalContactLaw &law = default_contact_law());
  }  // namespace contact_fem
}  // namespace pscreep
