// The loading paths of the 3-D model (docs/aggregate_dem.md, "Loading paths"); z is axial.
//   isostatic:  the cube under p_c (one length: the mean normal stress is p_c), the paper's model
//   oedometric: no lateral strain (L_x, L_y held), sigma_zz = sigma_v
//   triaxial:   L_x = L_y under the mean lateral stress sigma_3, sigma_zz = sigma_1 = R sigma_3
//   strain_rate (creep only): loaded as the isostatic cube, then L_z shortens at a constant
//               rate, L_z = L_z0 (1 - rate t), with L_x = L_y under sigma_3; sigma_zz follows
// A path has one stress s: p_c, sigma_v or sigma_3 (Compaction/Pressures, Creep/Confining
// pressure). An equilibrium on it is a stress-controlled solve that moves the path's box axes
// (each such solve minimises an exact enthalpy U + s V, the other lengths held); the triaxial
// path iterates on L_z around solves that hold it (secant), until sigma_zz = R s.
#pragma once

#include "equilibrium.h"

#include <functional>

namespace dealii
{
  class ParameterHandler;
}

namespace pscreep::aggregate_dem
{
  enum class LoadingPath
  {
    isostatic,
    oedometric,
    triaxial,
    strain_rate
  };
  const char *loading_path_name(LoadingPath p);

  /// Section "Loading".
  struct LoadingParameters
  {
    LoadingPath path = LoadingPath::isostatic;
    double axial_stress_ratio = 1.;   // R = sigma_1 / sigma_3 (triaxial)
    double axial_strain_rate = 1e-6;  // 1/s, d(1 - L_z/L_z0)/dt (strain_rate)

    void add_parameters(dealii::ParameterHandler &prm);
    void validate() const;
    /// The box lengths the stress unknown moves: all (isostatic), z (oedometric), x and y
    /// (triaxial, strain_rate).
    BoxAxes stress_axes() const;
    /// Those of the loading before a creep: the cube on the strain-rate path, else stress_axes().
    BoxAxes loading_axes() const { return path == LoadingPath::strain_rate ? all_axes() : stress_axes(); }
  };

  /// A stress-controlled solve from the path's start state with L_z (and the z coordinates)
  /// times f; it leaves its equilibrium in `pack`.
  using HeldAxialSolve = std::function<EquilibriumReport(SpherePack &pack, double f)>;

  /// The equilibrium at the path's stress s: solve(pack, 1), and on the triaxial path the
  /// secant iteration on f until |sigma_zz - R s| L_x L_y <= `force_tolerance` (N), the
  /// tolerance of the box equation. The report sums the work of every solve, and its
  /// pressure_error is the larger of the lateral and the axial one. ConvergenceError if
  /// sigma_zz jumps across the target between iterates (a rearrangement) or the iteration
  /// does not converge in 40 solves.
  EquilibriumReport equilibrium_on_path(const LoadingParameters &path, SpherePack &pack, double s,
                                        double force_tolerance, const HeldAxialSolve &solve);
  /// The same with stress-controlled solves of `solver` (its box axes set for the path), each
  /// from `pack` as it is on entry.
  EquilibriumReport stress_controlled_on_path(const LoadingParameters &path, EquilibriumSolver &solver,
                                              SpherePack &pack, const ContactMemoryMap &memory, double s);
}  // namespace pscreep::aggregate_dem
