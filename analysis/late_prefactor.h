// The prefactor of the late power law, the paper's convention for its Table 2's late values.
//
// Each run of a family (runs that differ only in p_c, or only in T) is fitted as
// eps = A_j t^xi over its late window, with one xi shared by the family: the paper reads its
// late curves as parallel in log-log. A shared xi also makes the differences of ln A_j
// independent of the time unit (with one xi per run, ln A_j would shift by xi_j ln(unit)).
// If eps = c (K t)^xi with K ~ p_c^n exp(-H/RT), then A ~ K^xi, so the slopes of ln A against
// ln p_c and -R times against 1/T are xi n and xi H: what the paper's Table 2 calls n_inf and
// H_inf.
#pragma once

#include "apparent_parameters.h"
#include "creep_exponents.h"

#include <string>
#include <vector>

namespace pscreep::analysis
{
  struct LatePrefactorFit
  {
    bool available = false;
    std::string note;                  // why not available
    double shared_xi = 0.;             // the family's common late exponent
    std::vector<double> ln_prefactor;  // ln(A_j / 1) with t in s, one per member
    /// The slope of ln A over the family's variable as n or H [kJ/mol]. `nonparallel`: how far
    /// it moves when each run keeps its own late xi (t in units of the family's mean window
    /// centre), the ambiguity of a prefactor of curves that are not parallel. uncertainty: the
    /// larger of the slope's standard error and `nonparallel`; < 0 when undefined (two runs).
    double value = 0., uncertainty = -1., nonparallel = 0.;
    double r_squared = 0.;
  };

  /// The late power laws of the family's members, each over the late window of its own
  /// `exponents` (the CreepExponents of the same runs), sampled at `points_per_decade`.
  LatePrefactorFit fit_late_prefactor(const ApparentFamily &family, const std::vector<AnalysedRun> &runs,
                                      const std::vector<CreepExponents> &exponents, unsigned int points_per_decade);
}  // namespace pscreep::analysis
