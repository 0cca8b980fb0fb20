// Pressure-solution creep of the 1-D chain: integrates d(Delta u_i)/dt = rate law (N, a_i)
// with the chain in force equilibrium at every stage, until a stop strain or a final time.
#pragma once

#include "../common/creep_integrator.h"
#include "../common/parameters.h"
#include "grain_chain.h"

#include <map>
#include <string>
#include <vector>

namespace pscreep
{
  class ProgressReporter;
}  // namespace pscreep

namespace pscreep::chain
{
  struct ChainRunParameters
  {
    double stop_strain = 0.14;
    NumberList report_strains{"0.01, 0.02, 0.05, 0.1, 0.14"};
    double final_time = 1e18;  // s
    unsigned long max_steps = 1000000;
    CreepIntegrator::Parameters integrator;
  };

  /// Time series of one contact family (mean over its contacts).
  struct FamilySeries
  {
    std::vector<double> a, a0, N, delta_u, rate;
    void push(const ChainState &s, const std::vector<double> &delta_u, const std::vector<double> &rates,
              const std::vector<std::size_t> &members);
  };

  struct ChainResult
  {
    std::vector<double> time, strain, time_step;
    FamilySeries grain_grain, grain_wall;
    /// Report strain -> time at which the strain is reached (interpolated on the dense
    /// output of the integrator, then located by root finding: see docs/chain.md).
    std::map<double, double> time_at_strain;
    ChainState final_state;
    std::vector<double> final_delta_u, final_rates;
    std::string stop_reason;
    unsigned long steps = 0, rejected_steps = 0, rate_evaluations = 0;
  };

  ChainResult run_chain_creep(const GrainChain &chain, const ContactKinetics &kinetics, const RateLaw &law,
                              const ChainRunParameters &settings, ProgressReporter *progress = nullptr);
}  // namespace pscreep::chain
