#include "chain_creep.h"

#include "../common/input_error.h"
#include "../common/progress.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace pscreep::chain
{
  void FamilySeries::push(const ChainState &s, const std::vector<double> &du, const std::vector<double> &rates,
                          const std::vector<std::size_t> &members)
  {
    double sa = 0., sa0 = 0., sdu = 0., sr = 0.;
    for (std::size_t i : members)
      {
        sa += s.contacts[i].radius;
        sa0 += s.flat_radius[i];
        sdu += du[i];
        sr += rates[i];
      }
    const double m = members.size();
    a.push_back(sa / m);
    a0.push_back(sa0 / m);
    N.push_back(s.force);
    delta_u.push_back(sdu / m);
    rate.push_back(sr / m);
  }

  namespace
  {
    // Time in [t0, t1] at which strain(t) = target, on the dense output of the step.
    template <class StrainAt>
    double locate_strain(StrainAt strain_at, double t0, double e0, double t1, double e1, double target)
    {
      return locate_crossing([&](double t) { return strain_at(t) - target; }, t0, e0 - target, t1, e1 - target);
    }
  }  // namespace

  namespace
  {
    void require_stop_criteria(const ChainRunParameters &settings)
    {
      require_positive("Time stepping/Stop strain", settings.stop_strain, "");
      if (!(settings.stop_strain < 1.)) throw_out_of_range("Time stepping/Stop strain", settings.stop_strain, "< 1");
      require_positive("Time stepping/Final time", settings.final_time, "s");
    }

    /// Records the chain's state (equilibrium, rates, family means) at the times of a run.
    class ChainRecorder
    {
    public:
      ChainRecorder(const GrainChain &chain, const ContactKinetics &kinetics, const RateLaw &law, ChainResult &result)
          : chain_(chain), kinetics_(kinetics), law_(law), result_(result)
      {
        for (std::size_t i = 0; i < chain.n_contacts(); ++i) (chain.is_wall_contact(i) ? gw_ : gg_).push_back(i);
      }

      void record(double t, const std::vector<double> &du, double dt)
      {
        const ChainState s = chain_.equilibrium(du);
        std::vector<double> rates;
        chain_.convergence_rates(s, kinetics_, law_, rates);
        result_.time.push_back(t);
        result_.strain.push_back(s.strain);
        result_.time_step.push_back(dt);
        if (!gg_.empty()) result_.grain_grain.push(s, du, rates, gg_);
        result_.grain_wall.push(s, du, rates, gw_);
        result_.final_state = s;
        result_.final_delta_u = du;
        result_.final_rates = rates;
      }

    private:
      const GrainChain &chain_;
      const ContactKinetics &kinetics_;
      const RateLaw &law_;
      ChainResult &result_;
      std::vector<std::size_t> gg_, gw_;  // grain-grain and grain-wall contacts
    };

    /// The report strains not reached yet, ascending.
    std::vector<double> pending_report_strains(const ChainRunParameters &settings)
    {
      std::vector<double> pending;
      for (double e : settings.report_strains)
        if (e > 0.) pending.push_back(e);
      std::sort(pending.begin(), pending.end());
      return pending;
    }
  }  // namespace

  ChainResult run_chain_creep(const GrainChain &chain, const ContactKinetics &kinetics, const RateLaw &law,
                              const ChainRunParameters &settings, ProgressReporter *progress)
  {
    require_stop_criteria(settings);
    auto rates_of = [&](double, const std::vector<double> &du, std::vector<double> &dydt) {
      chain.convergence_rates(chain.equilibrium(du), kinetics, law, dydt);
    };
    CreepIntegrator integrator(rates_of, settings.integrator);
    integrator.initialize(0., std::vector<double>(chain.n_contacts(), 0.));

    ChainResult result;
    ChainRecorder recorder(chain, kinetics, law, result);
    recorder.record(0., integrator.state(), 0.);
    std::vector<double> pending = pending_report_strains(settings);
    auto strain_at = [&](double t) { return chain.equilibrium(integrator.interpolate(t)).strain; };
    double strain = 0.;
    while (true)
      {
        if (integrator.accepted_steps() >= settings.max_steps)
          {
            result.stop_reason = "maximum number of steps";
            break;
          }
        integrator.step(settings.final_time);
        const double t0 = integrator.previous_time(), t1 = integrator.time();
        const double e1 = chain.equilibrium(integrator.state()).strain;
        for (; !pending.empty() && pending.front() <= e1; pending.erase(pending.begin()))
          result.time_at_strain[pending.front()] = locate_strain(strain_at, t0, strain, t1, e1, pending.front());
        if (e1 >= settings.stop_strain)
          {
            const double ts = locate_strain(strain_at, t0, strain, t1, e1, settings.stop_strain);
            recorder.record(ts, integrator.interpolate(ts), ts - t0);
            result.stop_reason = "stop strain";
            break;
          }
        strain = e1;
        recorder.record(t1, integrator.state(), t1 - t0);
        if (t1 >= settings.final_time)
          {
            result.stop_reason = "final time";
            break;
          }
        if (progress) progress->update(t1, strain, strain / settings.stop_strain);
      }
    result.steps = integrator.accepted_steps();
    result.rejected_steps = integrator.rejected_steps();
    result.rate_evaluations = integrator.rate_evaluations();
    if (progress) progress->finish(result.time.back(), result.strain.back());
    return result;
  }
}  // namespace pscreep::chain
