// A pack of spheres in a box [0, L_x] x [0, L_y] x [0, L_z] (a cube unless a loading path
// has strained it along some axes): either six rigid, frictionless, insoluble walls
// (docs/physics.md, section 6) or a periodic cell (minimum-image convention: a pair touches
// through its nearest image); and the random loose cloud it starts from.
#pragma once

#include <Eigen/Core>

#include <cmath>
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

  /// The box lengths that a stress-controlled solve moves as its one box unknown c: 1 on an
  /// axis it moves (L_a = c: the moved lengths are equal), 0 on a held one. The cube is
  /// (1, 1, 1), the axial length (0, 0, 1), the lateral ones (1, 1, 0).
  using BoxAxes = Eigen::Vector3d;
  inline BoxAxes all_axes() { return BoxAxes::Ones(); }
  /// The mean normal stress of the moved axes, which balances the load of a stress-controlled
  /// solve: the pack's mean stress `pressure` for the cube, else the mean of `axis_stress`.
  inline double mean_stress_of_axes(const BoxAxes &axes, double pressure, const Eigen::Vector3d &axis_stress)
  {
    return axes == all_axes() ? pressure : axis_stress.cwiseProduct(axes).sum() / axes.sum();
  }

  struct SpherePack
  {
    std::vector<double> radius;                     // m
    std::vector<Eigen::Vector3d> position;          // centres, m; walls: the faces of [0, L]^3
    Eigen::Vector3d box = Eigen::Vector3d::Zero();  // L_x, L_y, L_z, m
    Boundary boundary = Boundary::walls;
    // Periodic: the centres are not wrapped into [0, L)^3 (a sphere keeps its coordinates
    // while it crosses a face); every separation goes through the nearest image.

    bool periodic() const { return boundary == Boundary::periodic; }
    /// The image shift s (-1, 0 or 1 per axis) that makes x_j - x_i + L s (L s: per axis) the
    /// nearest image of the pair; zero in a walled box.
    Eigen::Vector3d image_shift(unsigned int i, unsigned int j) const;
    /// x_j - x_i through the nearest image (in a walled box, x_j - x_i).
    Eigen::Vector3d separation(unsigned int i, unsigned int j) const
    {
      const Eigen::Vector3d d = position[j] - position[i];
      return periodic() ? Eigen::Vector3d(d + box.cwiseProduct(image_shift(i, j))) : d;
    }

    bool cube() const { return box[0] == box[1] && box[1] == box[2]; }
    /// L_x L_y L_z, m^3 (a cube's L^3 as std::pow, as it was before the lengths were per axis).
    double volume() const { return cube() ? std::pow(box[0], 3) : box.prod(); }
    /// The common length of the moved axes; InputError if they differ.
    double box_coordinate(const BoxAxes &axes) const;
    void set_box_coordinate(const BoxAxes &axes, double c);

    std::size_t size() const { return radius.size(); }
    /// Sum of the full sphere volumes, m^3 (dissolved caps are accounted for elsewhere).
    double sphere_volume() const;
    double mean_radius() const;
    double max_radius() const;
    double min_radius() const;
    /// Multiplies every length (radii, positions, box) by s.
    void scale(double s);
    /// Affine isotropic strain: centres and box lengths times f, radii unchanged (the walls
    /// carry the spheres along).
    void strain_affinely(double f);
    /// The same per axis: coordinate a and L_a times f_a.
    void strain_affinely(const Eigen::Vector3d &f);
  };

  /// The load term sigma V of a stress-controlled solve on `axes` and its first two
  /// derivatives in the box unknown c (the held lengths fixed): an exact potential.
  struct BoxWork
  {
    double work = 0., force = 0., curvature = 0.;  // J, N, N/m
  };
  BoxWork box_work(const SpherePack &pack, const BoxAxes &axes, double sigma);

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
