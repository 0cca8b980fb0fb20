#include "cap_geometry.h"

#include "material.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pscreep
{
  namespace cap_geometry
  {
    double flat_radius_grain_grain(double r_i, double r_j, double h0)
    {
      if (h0 >= r_i + r_j) return 0.;
      if (h0 <= std::abs(r_i - r_j))
        throw std::domain_error("cap geometry: centre distance " + std::to_string(h0) +
                                " m leaves one sphere inside the other");
      // a0^2 = r_i^2 - x^2 with x = (h0^2 + r_i^2 - r_j^2)/(2 h0), written as a product of
      // four positive factors so that small flats keep their digits.
      const double prod = (r_i + r_j - h0) * (h0 + r_i - r_j) * (h0 - r_i + r_j) * (h0 + r_i + r_j);
      return std::sqrt(prod) / (2. * h0);
    }

    double centre_distance_grain_grain(double r_i, double r_j, double a0)
    {
      return std::sqrt((r_i - a0) * (r_i + a0)) + std::sqrt((r_j - a0) * (r_j + a0));
    }

    double flat_radius_grain_wall(double r, double h0)
    {
      if (h0 >= r) return 0.;
      if (h0 <= 0.) throw std::domain_error("cap geometry: grain centre at or behind the wall");
      return std::sqrt((r - h0) * (r + h0));
    }

    double centre_distance_grain_wall(double r, double a0) { return std::sqrt((r - a0) * (r + a0)); }

    double cap_volume(double r, double a0)
    {
      const double h = a0 * a0 / (r + std::sqrt((r - a0) * (r + a0)));  // r - sqrt(r^2 - a0^2)
      return pi * h * h * (3. * r - h) / 3.;
    }
  }  // namespace cap_geometry
}  // namespace pscreep
