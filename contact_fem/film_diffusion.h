// Eq. 4 on the contact disc 0 <= r <= a with eq. 3 as source, for theta = ln(c/c0):
//
//   rho_f Z (1/r) d/dr( r e^theta dtheta/dr ) + J = 0,   J = rho_s K_s (X(r) - theta),
//   X = Omega_s sigma_n / (k T),   theta(a) = 0 (c = c0 at the rim),   theta'(0) = 0,
//
// (Z = c0 w f_r D_m; the e^theta is c/c0: the full nonlinear ln term.) Q1 finite elements
// on a 1-D deal.II mesh whose vertices are the radial contact nodes of the elastic solve (so
// sigma_n needs no interpolation), Newton with a backtracking line search on the residual
// norm, robust for X from 0 to ~100. The rim flux is the variationally consistent one (the
// residual of the rim node), so that mass balance holds to the Newton tolerance.
#pragma once

#include "../common/material.h"

#include <vector>

namespace pscreep
{
  namespace contact_fem
  {
    struct FilmTransportParameters
    {
      double newton_tolerance = 1e-11;  // relative residual
      unsigned int max_newton_iterations = 100;
      bool linearised = false;  // ln(c/c0) ~ c/c0 - 1 (verification against Bessel)
    };

    struct FilmSolution
    {
      std::vector<double> r;          // nodes, m
      std::vector<double> theta;      // ln(c/c0) (linearised: c/c0 - 1)
      std::vector<double> c;          // solute mass fraction
      std::vector<double> J;          // eq. 3 at the nodes, kg m^-2 s^-1
      double dissolution_rate = 0.;   // integral of J over the disc, kg/s
      double rim_flux = 0.;           // solute flux out of the rim (consistent), kg/s
      double rim_flux_gradient = 0.;  // the same from -2 pi a rho_f Z dc/dr at the rim, kg/s
      unsigned int newton_iterations = 0;
      double residual = 0.;  // final relative residual

      /// Mean dissolution rate over the disc as a rate of thickness, integral J dA / (rho_s pi a^2), m/s.
      double mean_thickness_rate(double solid_density) const;
    };

    class FilmDiffusion
    {
    public:
      FilmDiffusion(const ContactKinetics &kinetics, const FilmTransportParameters &settings = {});
      /// `r`: nodes 0 = r_0 < ... < r_n = a; `driving_force`: X at the nodes.
      /// `guess`: theta at the same nodes (e.g. the previous time step), optional.
      FilmSolution solve(const std::vector<double> &r, const std::vector<double> &driving_force,
                         const std::vector<double> *guess = nullptr) const;

    private:
      const ContactKinetics kinetics;
      const FilmTransportParameters settings;
    };
  }  // namespace contact_fem
}  // namespace pscreep
