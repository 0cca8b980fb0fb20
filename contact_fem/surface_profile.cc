#include "surface_profile.h"

#include "elastic_grain.h"

#include "../common/input_error.h"

#include <algorithm>
#include <string>

namespace pscreep
{
  namespace contact_fem
  {
    std::vector<double> sphere_profile(const ElasticGrain &grain, double R) { return flat_profile(grain, R, 0.); }

    std::vector<double> flat_profile(const ElasticGrain &grain, double R, double a0)
    {
      if (!(a0 >= 0. && a0 < R))
        throw_out_of_range("Contact geometry/Initial flat radius", a0,
                           "in [0, R) with R = " + std::to_string(R) + " m");
      const double z0 = sphere_cap_height(R, a0);
      std::vector<double> z;
      for (const double r : grain.node_radii())
        {
          if (r >= R) throw_out_of_range("Mesh/zone radius", r, "< R (profile radius)");
          z.push_back(std::max(0., sphere_cap_height(R, r) - z0));
        }
      return z;
    }

    double interpolate(const std::vector<double> &r, const std::vector<double> &v, double x)
    {
      if (x <= r.front()) return v.front();
      if (x >= r.back()) return v.back();
      const auto k = std::upper_bound(r.begin(), r.end(), x) - r.begin();
      const double t = (x - r[k - 1]) / (r[k] - r[k - 1]);
      return (1. - t) * v[k - 1] + t * v[k];
    }

    std::vector<double> tabulated_profile(const ElasticGrain &grain, const std::vector<double> &r,
                                          const std::vector<double> &z)
    {
      const std::string name = "Contact geometry/Profile table";
      if (r.size() != z.size() || r.size() < 2)
        throw InputError(name + ": radii and heights must be lists of the same length >= 2");
      if (r.front() != 0.) throw_out_of_range(name + " radius[0]", r.front(), "= 0 (the axis)");
      for (std::size_t k = 0; k < r.size(); ++k)
        {
          if (!(z[k] >= 0.)) throw_out_of_range(name + " height[" + std::to_string(k) + "]", z[k], ">= 0 m");
          if (k > 0 && !(r[k] > r[k - 1]))
            throw_out_of_range(name + " radius[" + std::to_string(k) + "]", r[k],
                               "> radius[" + std::to_string(k - 1) + "] (strictly increasing)");
          if (k > 0 && z[k] < z[k - 1])
            throw_out_of_range(name + " height[" + std::to_string(k) + "]", z[k],
                               ">= height[" + std::to_string(k - 1) +
                                 "] (the surface must rise monotonically away from the axis)");
        }
      if (r.back() < grain.node_radii().back())
        throw_out_of_range(name + " last radius", r.back(),
                           ">= the contact zone radius " + std::to_string(grain.node_radii().back()) + " m");
      const double z_min = *std::min_element(z.begin(), z.end());
      std::vector<double> out;
      for (const double x : grain.node_radii()) out.push_back(interpolate(r, z, x) - z_min);
      return out;
    }
  }  // namespace contact_fem
}  // namespace pscreep
