// The 1-D chain (docs/physics.md, "1-D chains"): n identical spheres in a line between two
// rigid insoluble walls, x-motion only. Frictionless and x-only, so every contact carries the
// same force N; the wall distance is the sum of the loaded contact distances
//   L = sum_contacts (h0_i - Delta h_i(N)),   h0_i = h0_i(0) - Delta u_i.
// Contacts are numbered 0 (left wall), 1..n-1 (grain-grain), n (right wall). The flats follow
// Delta u through the flat geometry (common/flat_geometry.h; the cap by default): the elastic
// flat of the contact law from the cap's flat at h0 and the initial flat, and the stressed
// radius the rate law sees.
#pragma once

#include "../common/contact_family.h"
#include "../common/contact_law.h"
#include "../common/flat_geometry.h"
#include "../common/material.h"
#include "../common/rate_law.h"

#include <string>
#include <vector>

namespace pscreep::chain
{
  enum class ChainLoading
  {
    oedometric,  // N = 4 r^2 p
    isostatic    // N = 4 r^2 (1 - eps)^2 p  (fixed packing, isotropic strain)
  };

  struct ChainSetup
  {
    unsigned int n_grains = 10;
    double radius = 40e-6;                     // m
    double initial_flat_grain_grain = 2.5e-6;  // a0, m
    double initial_flat_grain_wall = 9.4e-6;   // a0, m
    ChainLoading loading = ChainLoading::oedometric;
    double pressure = 80e6;  // p_x or p_c, Pa
    void validate() const;
  };

  /// The equilibrium state of the chain for given dissolved thicknesses.
  struct ChainState
  {
    double force = 0.;                    // N, the same at every contact
    double wall_distance = 0.;            // L, m
    double strain = 0.;                   // 1 - L/L0
    std::vector<double> flat_radius;      // elastic flat a0 per contact, m
    std::vector<double> cap_flat_radius;  // the cap's flat of the dissolved spheres per contact, m
    // per contact: Delta h and stiffness of the contact law at a0; a: the stressed radius the
    // rate law sees (the contact law's at the geometry's stressed flat, at the same force)
    std::vector<ContactState> contacts;
  };

  class GrainChain
  {
  public:
    /// `contact_law` and `geometry` must outlive the chain.
    GrainChain(const ChainSetup &setup, const Material &material,
               const NormalContactLaw &contact_law = default_contact_law(),
               const FlatGeometry &geometry = default_flat_geometry());

    std::size_t n_contacts() const { return setup_.n_grains + 1; }
    bool is_wall_contact(std::size_t i) const { return i == 0 || i == setup_.n_grains; }
    const ChainSetup &setup() const { return setup_; }

    /// Force equilibrium for dissolved thicknesses delta_u (m). Throws ConvergenceError if the
    /// isostatic force balance does not converge, InputError if a contact has dissolved away.
    ChainState equilibrium(const std::vector<double> &delta_u) const;
    /// d(Delta u)/dt of every contact in `state` by `law`.
    void convergence_rates(const ChainState &state, const ContactKinetics &kinetics, const RateLaw &law,
                           std::vector<double> &rates) const;

    double initial_wall_distance() const { return L0_; }

  private:
    /// The family of contact i and its modulus, r_ij, initial flat and initial h0.
    struct Family
    {
      FamilyContact contact;
      double E_star, r_ij, a0_start, h0;
    };
    const Family &family(std::size_t i) const { return is_wall_contact(i) ? wall_ : grains_; }

    ChainSetup setup_;
    const NormalContactLaw &contact_law_;
    const FlatGeometry &geometry_;
    Family grains_, wall_;
    double L0_;
    double wall_distance(const std::vector<double> &delta_u, double force, ChainState *out) const;
    /// Replaces the radii of `s` by the stressed radii (outside the force balance's iterations).
    void set_stressed_radii(ChainState &s) const;
  };
}  // namespace pscreep::chain
