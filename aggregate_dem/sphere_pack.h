// A pack of spheres in a cube [0, L]^3: either a box of six rigid, frictionless, insoluble
// walls (docs/physics.md, section 6) or a periodic cell (minimum-image convention: a pair
// touches through its nearest image); and the random loose cloud it starts from.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace pscreep::aggregate_dem
{
  enum class Boundary
  {
    walls,
    periodic
  };
  const char *boundary_name(Boundary b);

  struct SpherePack
  {
    std::vector<double> radius;             // m
    std::vector<Eigen::Vector3d> position;  // centres, m; walls: the faces of [0, L]^3
    double box_side = 0.;                   // L, m
    Boundary boundary = Boundary::walls;
    // Periodic: the centres are not wrapped into [0, L)^3 (a sphere keeps its coordinates
    // while it crosses a face); every separation goes through the nearest image.

    bool periodic() const { return boundary == Boundary::periodic; }
    /// The image shift s (-1, 0 or 1 per axis) that makes x_j - x_i + L s the nearest image
    /// of the pair; zero in a walled box.
    Eigen::Vector3d image_shift(unsigned int i, unsigned int j) const;
    /// x_j - x_i through the nearest image (in a walled box, x_j - x_i).
    Eigen::Vector3d separation(unsigned int i, unsigned int j) const
    {
      const Eigen::Vector3d d = position[j] - position[i];
      return periodic() ? Eigen::Vector3d(d + box_side * image_shift(i, j)) : d;
    }

    std::size_t size() const { return radius.size(); }
    /// Sum of the full sphere volumes, m^3 (dissolved caps are accounted for elsewhere).
    double sphere_volume() const;
    double mean_radius() const;
    double max_radius() const;
    double min_radius() const;
    /// Multiplies every length (radii, positions, box) by s.
    void scale(double s);
    /// Affine isotropic strain: centres and box side times f, radii unchanged (the walls carry
    /// the spheres along).
    void strain_affinely(double f);
  };

  /// Section "Pack": how the loose cloud is generated.
  struct PackParameters
  {
    long n_spheres = 240;        // > 0 (validate)
    double mean_radius = 40e-6;  // m
    double radius_std = 2.7e-6;  // m, of a uniform distribution
    std::uint64_t seed = 1;
    double initial_porosity = 0.8;  // porosity of the loose cloud in its box
    Boundary boundary = Boundary::walls;
    unsigned int max_attempts = 20000;  // random trials per sphere before giving up

    void add_parameters(dealii::ParameterHandler &prm);
    /// InputError for n <= 0, radius_std >= mean / sqrt(3) (a radius could be <= 0), porosity
    /// outside (0, 1).
    void validate() const;
  };

  /// Radii uniform in [mean - sqrt(3) std, mean + sqrt(3) std], centres placed one by one at
  /// random without overlap (random sequential addition) in a cube sized for the initial
  /// porosity (inside the walls, or anywhere in the periodic cell). Same seed -> same pack.
  /// InputError if the porosity cannot be reached.
  SpherePack generate_random_pack(const PackParameters &settings);
}  // namespace pscreep::aggregate_dem
