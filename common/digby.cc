#include "digby.h"

#include <cmath>

namespace pscreep
{
  namespace digby
  {
    double equivalent_radius(double r_i, double r_j) { return 2. * r_i * r_j / (r_i + r_j); }

    ContactState state_from_force(double E_star, double r_ij, double a0, double force)
    {
      ContactState c;
      c.force = force;
      if (force <= 0.)
        {
          c.force = 0.;
          c.radius = a0;
          return c;
        }
      // Depressed cubic s^3 + p s - q = 0 with p, q > 0: one real root (Cardano).
      const double p = 1.5 * a0 * a0;
      const double q = 3. * r_ij * force / (4. * E_star);
      const double u = std::cbrt(0.5 * q + std::sqrt(0.25 * q * q + p * p * p / 27.));
      const double v = -p / (3. * u);
      // s = u + v = q / (u^2 - u v + v^2): all terms positive, no cancellation.
      double s = q / (u * u + p / 3. + v * v);
      s -= (s * s * s + p * s - q) / (3. * s * s + p);  // Newton polish
      c.radius = std::sqrt(a0 * a0 + s * s);
      c.approach = 2. * c.radius * s / r_ij;
      c.stiffness = E_star * c.radius;
      return c;
    }

    double elastic_energy(double E_star, double r_ij, double a0, double approach)
    {
      if (approach <= 0.) return 0.;
      // U = int N dDelta h = (2 E*/r_ij^2) int_{a0}^{a} (8/3 a^4 - 2/3 a0^4) da.
      const double a = contact_radius(r_ij, a0, approach);
      const double a0_4 = a0 * a0 * a0 * a0;
      // a^5 - a0^5 and a - a0 factored through (a - a0) to keep digits for small approaches.
      const double s = r_ij * approach / (2. * a);
      const double d = s * s / (a + a0);  // a - a0 without cancellation
      const double sum5 = a0_4 + a0 * a0 * a0 * a + a0 * a0 * a * a + a0 * a * a * a + a * a * a * a;
      return 2. * E_star / (r_ij * r_ij) * d * (8. / 15. * sum5 - 2. / 3. * a0_4);
    }
  }  // namespace digby
}  // namespace pscreep
