#include "loading_path.h"

#include "../common/input_error.h"
#include "../common/parameters.h"

#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace pscreep::aggregate_dem
{
  const char *loading_path_name(LoadingPath p)
  {
    switch (p)
      {
        case LoadingPath::oedometric: return "oedometric";
        case LoadingPath::triaxial: return "triaxial";
        case LoadingPath::strain_rate: return "strain_rate";
        default: return "isostatic";
      }
  }

  void LoadingParameters::add_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Loading");
    add_parameter(prm, "Path", path,
                  {{"isostatic", LoadingPath::isostatic},
                   {"oedometric", LoadingPath::oedometric},
                   {"triaxial", LoadingPath::triaxial},
                   {"strain_rate", LoadingPath::strain_rate}},
                  "-",
                  "Axial direction z. isostatic: the cube under the confining pressure (its mean normal stress). "
                  "oedometric: L_x, L_y held (no lateral strain), sigma_zz = the pressure. triaxial: L_x = L_y under "
                  "the mean lateral stress sigma_3 = the pressure, sigma_zz = 'Axial stress ratio' x sigma_3. "
                  "strain_rate (creep only; a dry compaction is isostatic): loaded as the isostatic cube, then L_z "
                  "shortens at 'Axial strain rate' with L_x = L_y under sigma_3 = the pressure, and sigma_zz follows. "
                  "The pressure: Compaction/Pressures and Creep/Confining pressure.");
    add_parameter(prm, "Axial stress ratio", axial_stress_ratio, "-",
                  "R = sigma_1 / sigma_3 of the triaxial path (1: equal stresses, the shape free).",
                  dealii::Patterns::Double());
    add_parameter(prm, "Axial strain rate", axial_strain_rate, "1/s",
                  "d(1 - L_z/L_z0)/dt of the strain_rate path (> 0: shortening).", dealii::Patterns::Double());
    prm.leave_subsection();
  }

  void LoadingParameters::validate() const
  {
    if (!(axial_stress_ratio >= 0.2 && axial_stress_ratio <= 5.))
      throw_out_of_range("Loading/Axial stress ratio", axial_stress_ratio, "in [0.2, 5]");
    if (path == LoadingPath::strain_rate && !(axial_strain_rate > 0. && axial_strain_rate < 1.))
      throw_out_of_range("Loading/Axial strain rate", axial_strain_rate, "in (0, 1) 1/s");
  }

  BoxAxes LoadingParameters::stress_axes() const
  {
    switch (path)
      {
        case LoadingPath::oedometric: return BoxAxes(0., 0., 1.);
        case LoadingPath::triaxial:
        case LoadingPath::strain_rate: return BoxAxes(1., 1., 0.);
        default: return all_axes();
      }
  }

  namespace
  {
    std::string yield_message(const LoadingParameters &path, double target, double reached, double e)
    {
      return "triaxial path: no equilibrium with sigma_zz = " + std::to_string(target) +
             " Pa (R = " + std::to_string(path.axial_stress_ratio) +
             ") found: sigma_zz jumps across it as L_z shortens (" + std::to_string(reached) +
             " Pa at an axial strain of " + std::to_string(e) +
             " from the start of the solve), the pack rearranging. Each iterate restarts from the same state, so "
             "the iteration cannot follow a rearrangement (docs/aggregate_dem.md, \"Loading paths\"); try "
             "'Loading/Axial stress ratio' a little different or more 'Creep/Loading increments'";
    }

    void add_work(const EquilibriumReport &from, EquilibriumReport &to)
    {
      to.iterations += from.iterations;
      to.relaxation_iterations += from.relaxation_iterations;
      to.factorizations += from.factorizations;
      to.local_factorizations += from.local_factorizations;
      to.shifted_steps += from.shifted_steps;
      to.relaxation_restarts += from.relaxation_restarts;
    }
  }  // namespace

  EquilibriumReport stress_controlled_on_path(const LoadingParameters &path, EquilibriumSolver &solver,
                                              SpherePack &pack, const ContactMemoryMap &memory, double s)
  {
    const SpherePack start = pack;
    return equilibrium_on_path(path, pack, s, solver.force_tolerance(), [&](SpherePack &q, double f) {
      q = start;
      if (f != 1.) q.strain_affinely(Eigen::Vector3d(1., 1., f));
      return solver.solve_stress_controlled(q, memory, s);
    });
  }

  EquilibriumReport equilibrium_on_path(const LoadingParameters &path, SpherePack &pack, double s,
                                        double force_tolerance, const HeldAxialSolve &solve)
  {
    if (path.path != LoadingPath::triaxial) return solve(pack, 1.);
    // The axial compression e = 1 - f, sigma_zz rising with e. The first step assumes an
    // axial modulus of 100 sigma_1 (a Hertzian pack near 1 % strain); then secant steps,
    // kept inside the bracket once the root is bracketed, and at most 2e-3 each.
    const double target = path.axial_stress_ratio * s;
    EquilibriumReport earlier, r;  // the work of the solves before the last one, and the last
    double e = 0., e_prev = 0., res_prev = 0., lo = 0., hi = 0.;
    bool below = false, above = false;  // a state with sigma_zz below (at lo) / above (at hi) the target
    for (unsigned int k = 0; k < 40; ++k)
      {
        if (k > 0) add_work(r, earlier);
        r = solve(pack, 1. - e);
        const double residual = r.axis_stress[2] - target, area = pack.box[0] * pack.box[1];
        if (std::abs(residual) * area <= force_tolerance)
          {
            add_work(earlier, r);
            r.target_pressure = s;
            r.pressure_error = std::max(r.pressure_error, std::abs(residual) / target);
            return r;
          }
        // sigma_zz must rise with e: a state below the target at more compression than one
        // above it, or a bracket closed on a jump, is a rearrangement between the iterates.
        if ((residual < 0. && above && e > hi) || (residual > 0. && below && e < lo) ||
            (below && above && hi - lo < 1e-10))
          throw ConvergenceError(yield_message(path, target, r.axis_stress[2], e));
        if (residual < 0.) lo = below ? std::max(lo, e) : e, below = true;
        else hi = above ? std::min(hi, e) : e, above = true;
        double slope = 100. * target;  // Pa per unit strain
        if (k > 0 && e != e_prev && (residual - res_prev) / (e - e_prev) > 0.)
          slope = (residual - res_prev) / (e - e_prev);
        double next = e - residual / slope;
        next = std::clamp(next, e - 2e-3, e + 2e-3);
        if (below && above && !(next > lo && next < hi)) next = 0.5 * (lo + hi);
        e_prev = e;
        res_prev = residual;
        e = next;
      }
    throw ConvergenceError(yield_message(path, target, r.axis_stress[2], e) + " (40 solves)");
  }
}  // namespace pscreep::aggregate_dem
