// Small helpers shared by the contact_fem tests.
#pragma once

#include "../../contact_fem/elastic_contact.h"

#include <cmath>
#include <cstdio>

namespace contact_test
{
  using namespace pscreep;
  using namespace pscreep::contact_fem;

  inline ContactGeometry geometry(ContactFamily family, double a0, double R = 40e-6)
  {
    ContactGeometry g;
    g.grain_radius = R;
    g.family = family;
    g.initial_flat_radius = a0;
    return g;
  }

  inline MeshParameters mesh(double elements_per_radius = 50., double grading = 0.15, double body_radius_factor = 1.)
  {
    MeshParameters m;
    m.elements_per_contact_radius = elements_per_radius;
    m.grading = grading;
    m.body_radius_factor = body_radius_factor;
    return m;
  }

  /// The force that gives the contact radius a by Digby/Hertz (eq. 5 with eq. 6 inverted).
  inline double force_for_radius(const ContactGeometry &g, const Material &m, double a)
  {
    const double rij = g.equivalent_radius(), a0 = g.initial_flat_radius;
    const double dh = 2. * a * std::sqrt(a * a - a0 * a0) / rij;
    return digby::contact_force(g.contact_modulus(m), rij, a0, dh);
  }

  /// Largest |sigma_n - p0 sqrt(1 - r^2/a^2)| / p0 over r < 0.9 a (Hertz, a and p0 analytic).
  inline double hertz_stress_error(const ElasticLoadResult &r)
  {
    const double a = r.digby.radius, p0 = 3. * r.force / (2. * M_PI * a * a);
    double e = 0.;
    for (std::size_t i = 0; i < r.r.size(); ++i)
      if (r.r[i] < 0.9 * a)
        e = std::max(e, std::abs(r.sigma_n[i] - p0 * std::sqrt(1. - r.r[i] * r.r[i] / (a * a))) / p0);
    return e;
  }

  struct Errors
  {
    double radius, force_at_approach, stress, pressure_integral;
  };

  inline Errors errors(const ElasticLoadResult &r)
  {
    return {r.contact_radius / r.digby.radius - 1., r.force / r.digby_force_at_approach - 1., hertz_stress_error(r),
            r.pressure_integral / r.force - 1.};
  }

  inline void print(const char *label, double a_over_R, const ElasticLoadResult &r, const Errors &e)
  {
    std::printf("%-22s a/R = %6.3f  cells %6u  nodes %4u  it %2u  err a %+8.4f%%  err N(approach) %+8.4f%%"
                "  err sigma %7.4f%%  err int %+8.4f%%  %.3f s\n",
                label, a_over_R, r.n_cells, r.n_surface_nodes, r.active_set_iterations, 100. * e.radius,
                100. * e.force_at_approach, 100. * e.stress, 100. * e.pressure_integral,
                r.setup_seconds + r.solve_seconds);
  }
}  // namespace contact_test
