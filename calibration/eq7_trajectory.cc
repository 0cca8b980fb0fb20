#include "eq7_trajectory.h"

#include "../common/creep_integrator.h"
#include "../common/input_error.h"

#include <cmath>

namespace pscreep
{
  Eq7Trajectory integrate_eq7_trajectory(const Eq7TrajectoryCase &c, const Material &material,
                                         const RateLaw &law, double delta_u_end,
                                         double relative_tolerance, const NormalContactLaw &contact_law)
  {
    require_positive("grain radius", c.grain_radius, "m");
    require_positive("force", c.force, "N");
    require_positive("Delta u end", delta_u_end, "m");
    const FamilyContact contact = FamilyContact::identical_grains(c.family, c.grain_radius);
    const double E_star = contact.contact_modulus(material), r_ij = contact.equivalent_radius();
    const double h0_initial = contact.centre_distance(c.initial_flat_radius);
    const ContactKinetics kinetics = material.kinetics(c.temperature, c.film_retardation);

    auto flat = [&](double du) { return contact.flat_radius(h0_initial - du); };
    auto radius = [&](double du) { return contact_law.state_from_force(E_star, r_ij, flat(du), c.force).radius; };

    CreepIntegrator::Settings s;
    s.relative_tolerance = relative_tolerance;
    s.absolute_tolerance = 1e-14;
    CreepIntegrator integ(
      [&](const std::vector<double> &y, std::vector<double> &f) {
        f[0] = law.convergence_rate(kinetics, c.force, radius(y[0]));
      },
      s);
    integ.initialize(0., {0.});

    Eq7Trajectory t;
    auto record = [&](double time, double du) {
      const double a = radius(du);
      t.time.push_back(time);
      t.delta_u.push_back(du);
      t.contact_radius.push_back(a);
      t.flat_radius.push_back(flat(du));
      t.rate.push_back(law.convergence_rate(kinetics, c.force, a));
    };
    record(0., 0.);
    while (integ.state()[0] < delta_u_end)
      {
        if (integ.accepted_steps() > 1000000)
          throw ConvergenceError("eq. 7 trajectory: more than 1e6 steps; loosen the tolerance");
        integ.step();
        record(integ.time(), integ.state()[0]);
      }
    return t;
  }

  double time_to_reach(const std::vector<double> &time, const std::vector<double> &values,
                       double target)
  {
    for (std::size_t i = 1; i < values.size(); ++i)
      if (values[i] >= target && values[i - 1] < target)
        {
          const double w = (target - values[i - 1]) / (values[i] - values[i - 1]);
          if (time[i - 1] <= 0.) return w * time[i];
          return std::exp(std::log(time[i - 1]) + w * (std::log(time[i]) - std::log(time[i - 1])));
        }
    return values.empty() || values[0] < target ? -1. : time[0];
  }
}  // namespace pscreep
