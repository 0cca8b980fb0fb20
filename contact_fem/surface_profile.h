// Profiles of the lower grain surface, z_s(r) >= 0 = height above its lowest point, sampled
// at the candidate contact nodes of an ElasticGrain. The profile is data: the mesh is the full
// sphere (unless it follows the dissolved surface), a profile changes only the gap (see
// surface_contact.h).
#pragma once

#include <vector>

namespace pscreep
{
  namespace contact_fem
  {
    class ElasticGrain;

    /// A sphere of radius R (Hertz): z_s = R - sqrt(R^2 - r^2).
    std::vector<double> sphere_profile(const ElasticGrain &grain, double R);
    /// A sphere of radius R truncated by a flat of radius a0 < R (Digby):
    /// z_s = max(0, z_sphere(r) - z_sphere(a0)).
    std::vector<double> flat_profile(const ElasticGrain &grain, double R, double flat_radius);
    /// A tabulated profile (r_k, z_k), linearly interpolated: r strictly increasing from 0,
    /// z >= 0, non-decreasing in r (a monotone lower surface), and covering the contact zone.
    /// Throws InputError naming the first offending entry.
    std::vector<double> tabulated_profile(const ElasticGrain &grain, const std::vector<double> &r,
                                          const std::vector<double> &z);
    /// Linear interpolation of nodal values (r_k, v_k) at r (constant beyond the ends).
    double interpolate(const std::vector<double> &r, const std::vector<double> &v, double x);
  }  // namespace contact_fem
}  // namespace pscreep
