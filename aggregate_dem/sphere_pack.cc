#include "sphere_pack.h"

#include "cell_list.h"

#include "../common/input_error.h"
#include "../common/physical_ranges.h"
#include "../common/material.h"
#include "../common/parameters.h"

#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace pscreep::aggregate_dem
{
  const char *boundary_name(Boundary b) { return b == Boundary::periodic ? "periodic" : "walls"; }

  Eigen::Vector3d SpherePack::image_shift(unsigned int i, unsigned int j) const
  {
    if (!periodic()) return Eigen::Vector3d::Zero();
    const Eigen::Vector3d d = position[j] - position[i];
    return Eigen::Vector3d(-std::round(d[0] / box[0]), -std::round(d[1] / box[1]), -std::round(d[2] / box[2]));
  }

  double SpherePack::box_coordinate(const BoxAxes &axes) const
  {
    double c = 0.;
    for (int a = 0; a < 3; ++a)
      if (axes[a] != 0.)
        {
          if (c != 0. && box[a] != c)
            throw InputError("the box lengths (" + std::to_string(box[0]) + ", " + std::to_string(box[1]) + ", " +
                             std::to_string(box[2]) +
                             " m) that one stress-controlled unknown moves must be equal: the isostatic path needs a "
                             "cube, the triaxial and strain_rate paths L_x = L_y");
          c = box[a];
        }
    return c;
  }

  void SpherePack::set_box_coordinate(const BoxAxes &axes, double c)
  {
    for (int a = 0; a < 3; ++a)
      if (axes[a] != 0.) box[a] = c;
  }

  BoxWork box_work(const SpherePack &pack, const BoxAxes &axes, double sigma)
  {
    // sigma c^m times the held lengths; the cube's terms as p_c L^3, 3 p_c L^2 and 6 p_c L.
    const double c = pack.box_coordinate(axes);
    double held = 1.;
    for (int a = 0; a < 3; ++a)
      if (axes[a] == 0.) held *= pack.box[a];
    BoxWork w;
    switch (static_cast<int>(axes.sum()))
      {
        case 3:
          w.work = sigma * std::pow(c, 3);
          w.force = 3. * sigma * c * c;
          w.curvature = 6. * sigma * c;
          break;
        case 2:
          w.work = sigma * c * c * held;
          w.force = 2. * sigma * c * held;
          w.curvature = 2. * sigma * held;
          break;
        case 1:
          w.work = sigma * c * held;
          w.force = sigma * held;
          break;
        default: break;
      }
    return w;
  }

  double SpherePack::sphere_volume() const
  {
    double v = 0.;
    for (double r : radius) v += 4. / 3. * pi * r * r * r;
    return v;
  }

  double SpherePack::mean_radius() const
  {
    double s = 0.;
    for (double r : radius) s += r;
    return radius.empty() ? 0. : s / radius.size();
  }

  double SpherePack::max_radius() const
  {
    return radius.empty() ? 0. : *std::max_element(radius.begin(), radius.end());
  }

  double SpherePack::min_radius() const
  {
    return radius.empty() ? 0. : *std::min_element(radius.begin(), radius.end());
  }

  void SpherePack::scale(double s)
  {
    for (double &r : radius) r *= s;
    for (auto &x : position) x *= s;
    box *= s;
  }

  void SpherePack::strain_affinely(double f)
  {
    for (auto &x : position) x *= f;
    box *= f;
  }

  void SpherePack::strain_affinely(const Eigen::Vector3d &f)
  {
    for (auto &x : position) x = x.cwiseProduct(f);
    box = box.cwiseProduct(f);
  }

  void PackParameters::add_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;
    prm.enter_subsection("Pack");
    add_parameter(prm, "Number of spheres", n_spheres, "-", "Spheres in the pack (n > 0).", Integer());
    add_parameter(prm, "Mean radius", mean_radius, "m", "Mean of the uniform radius distribution.", Double());
    add_parameter(prm, "Radius standard deviation", radius_std, "m",
                  "Standard deviation of the uniform radius distribution (< mean/sqrt(3), so every radius is > 0).",
                  Double());
    add_parameter(prm, "Seed", seed, "-", "Seed of the random placement: same seed, same pack.", Integer(0));
    add_parameter(prm, "Initial porosity", initial_porosity, "-",
                  "Porosity 1 - V_spheres/L^3 of the loose random cloud the preparation starts from "
                  "(random sequential addition cannot go below about 0.65).",
                  Double());
    add_parameter(prm, "Boundary", boundary, {{"walls", Boundary::walls}, {"periodic", Boundary::periodic}}, "-",
                  "walls: a box of six rigid frictionless walls; periodic: a periodic cell (nearest-image "
                  "contacts, no walls, the stress is the contact virial over the cell volume).");
    add_parameter(prm, "Maximum placement attempts", max_attempts, "-",
                  "Random trials per sphere before the initial porosity is declared unreachable.", Integer(1));
    prm.leave_subsection();
  }

  void PackParameters::validate() const
  {
    if (n_spheres <= 0) throw_out_of_range("Pack/Number of spheres", n_spheres, "> 0");
    require_positive("Pack/Mean radius", mean_radius, "m");
    if (!(radius_std >= 0.) || !(radius_std * std::sqrt(3.) < mean_radius))
      throw_out_of_range("Pack/Radius standard deviation", radius_std,
                         ">= 0 and < mean radius/sqrt(3) = " + std::to_string(mean_radius / std::sqrt(3.)) +
                           " m (uniform radii must stay > 0)");
    // Random sequential addition jams near porosity 0.62: below 0.65 the placement fails.
    if (!(initial_porosity >= 0.65 && initial_porosity < 1.))
      throw_out_of_range("Pack/Initial porosity", initial_porosity,
                         "in [0.65, 1) (random sequential addition jams near 0.62)");
    require_count("Pack/Maximum placement attempts", max_attempts, 1000000);
    if (boundary == Boundary::periodic)
      {
        // A pair must touch through one image only: the cell, even fully dense, stays wider
        // than 2 (2 r_max + skin), for a skin up to half a mean radius (the cell list checks
        // the actual skin on every rebuild).
        const double r_max = mean_radius + std::sqrt(3.) * radius_std, width = 2. * (2. * r_max + 0.5 * mean_radius);
        const double volume_per_sphere = 4. / 3. * pi * std::pow(mean_radius, 3);
        const long needed = static_cast<long>(std::ceil(std::pow(width, 3) / volume_per_sphere));
        if (n_spheres < needed)
          throw_out_of_range("Pack/Number of spheres", n_spheres,
                             ">= " + std::to_string(needed) +
                               " in a periodic cell (so that a pair touches through one image only)");
      }
    // Neighbour lists, the sparse Newton Hessian of the equilibrium (3 x 3 blocks per contact)
    // and its factorisation: about 20 kB per sphere.
    require_memory("Pack/Number of spheres", n_spheres, 2e4 * n_spheres);
  }

  SpherePack generate_random_pack(const PackParameters &s)
  {
    s.validate();
    std::mt19937_64 rng(s.seed);
    // Uniform deviates built from the raw engine output (not std::uniform_real_distribution,
    // whose algorithm differs between standard libraries): same seed, same pack everywhere.
    auto uniform = [&rng]() { return (rng() >> 11) * 0x1.0p-53; };

    SpherePack pack;
    const double half_width = std::sqrt(3.) * s.radius_std;
    for (unsigned int i = 0; i < static_cast<unsigned int>(s.n_spheres); ++i)
      pack.radius.push_back(s.mean_radius - half_width + 2. * half_width * uniform());
    const double L = std::cbrt(pack.sphere_volume() / (1. - s.initial_porosity));
    pack.box.setConstant(L);
    const double r_max = pack.max_radius();
    if (2. * r_max >= L)
      throw_out_of_range("Pack/Initial porosity", s.initial_porosity,
                         "larger: the box would be smaller than one sphere");

    // A uniform grid of cells of one largest diameter; each placed sphere is checked against
    // the spheres of the 27 cells around it (through the faces in a periodic cell).
    const bool periodic = s.boundary == Boundary::periodic;
    pack.boundary = s.boundary;
    const int m = std::max(1, static_cast<int>(L / (2. * r_max)));
    const double cell = L / m;
    std::vector<std::vector<unsigned int>> cells(m * m * m);
    auto cell_of = [&](double x) { return std::clamp(static_cast<int>(x / cell), 0, m - 1); };
    std::vector<int> near;  // the cells around one cell, each once
    for (unsigned int i = 0; i < static_cast<unsigned int>(s.n_spheres); ++i)
      {
        const double r = pack.radius[i];
        bool placed = false;
        for (unsigned int attempt = 0; attempt < s.max_attempts && !placed; ++attempt)
          {
            Eigen::Vector3d x;
            for (int c = 0; c < 3; ++c) x[c] = periodic ? L * uniform() : r + (L - 2. * r) * uniform();
            const int cx = cell_of(x[0]), cy = cell_of(x[1]), cz = cell_of(x[2]);
            cells_around(cx, cy, cz, {{m, m, m}}, periodic, near);
            bool overlap = false;
            for (int k : near)
              {
                for (unsigned int j : cells[k])
                  {
                    Eigen::Vector3d d = pack.position[j] - x;
                    if (periodic)
                      for (int c = 0; c < 3; ++c) d[c] -= L * std::round(d[c] / L);
                    if (d.norm() < r + pack.radius[j])
                      {
                        overlap = true;
                        break;
                      }
                  }
                if (overlap) break;
              }
            if (!overlap)
              {
                pack.position.push_back(x);
                cells[(cx * m + cy) * m + cz].push_back(i);
                placed = true;
              }
          }
        if (!placed)
          throw InputError("parameter 'Pack/Initial porosity' = " + std::to_string(s.initial_porosity) +
                           " is unreachable: sphere " + std::to_string(i) + " of " + std::to_string(s.n_spheres) +
                           " found no free place in " + std::to_string(s.max_attempts) +
                           " random trials; use a larger initial porosity (e.g. >= 0.7)");
      }
    return pack;
  }
}  // namespace pscreep::aggregate_dem
