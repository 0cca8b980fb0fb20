#include "eq7_trajectory.h"

#include "../common/creep_integrator.h"
#include "../common/input_error.h"

#include <cmath>

namespace pscreep::calibration
{
  ContactAtConstantForce::ContactAtConstantForce(const Eq7TrajectoryCase &c, const Material &material,
                                                 const NormalContactLaw &contact_law, const FlatGeometry &geometry)
      : law_(contact_law), geometry_(geometry), contact_(FamilyContact::identical_grains(c.family, c.grain_radius)),
        force_(c.force)
  {
    require_positive("grain radius", c.grain_radius, "m");
    require_positive("force", c.force, "N");
    E_star_ = contact_.contact_modulus(material);
    r_ij_ = contact_.equivalent_radius();
    // The initial flat is the cap's and the elastic one at once (as a prepared contact of the
    // DEM and the chain): the geometry changes only what dissolution adds to it.
    a0_start_ = c.initial_flat_radius;
    h0_initial_ = contact_.centre_distance(a0_start_);
    approach0_ = 0.;
    approach0_ = state(0.).approach;
  }

  ContactState ContactAtConstantForce::state(double delta_u) const
  {
    const double a0_cap = contact_.flat_radius(h0_initial_ - delta_u);
    const double a0 = geometry_.elastic_flat_radius(a0_cap, a0_start_, delta_u);
    ContactState s = law_.state_from_force(E_star_, r_ij_, a0, force_);
    s.radius = geometry_.stressed_radius(a0_cap, a0_start_, a0, s.radius, [&](double flat) {
      return law_.state_from_force(E_star_, r_ij_, flat, force_).radius;
    });
    return s;
  }

  Eq7Trajectory integrate_eq7_trajectory(const Eq7TrajectoryCase &c, const Material &material, const RateLaw &law,
                                         double delta_u_end, double relative_tolerance,
                                         const NormalContactLaw &contact_law, const FlatGeometry &geometry)
  {
    require_positive("Delta u end", delta_u_end, "m");
    const ContactAtConstantForce contact(c, material, contact_law, geometry);
    const ContactKinetics kinetics = material.kinetics(c.temperature, c.film_retardation);
    auto radius = [&](double du) { return contact.state(du).radius; };

    CreepIntegrator::Parameters s;
    s.relative_tolerance = relative_tolerance;
    s.absolute_tolerance = 1e-14;
    CreepIntegrator integ(
      [&](double, const std::vector<double> &y, std::vector<double> &f) {
        f[0] = law.convergence_rate_at_flat(kinetics, c.force, radius(y[0]), contact.law_flat_radius(y[0]));
      },
      s);
    integ.initialize(0., {0.});

    Eq7Trajectory t;
    auto record = [&](double time, double du) {
      const ContactState st = contact.state(du);
      const double a = st.radius;
      t.time.push_back(time);
      t.delta_u.push_back(du);
      t.contact_radius.push_back(a);
      t.elastic_approach.push_back(st.approach);
      t.convergence.push_back(du + st.approach - contact.approach0());
      t.flat_radius.push_back(contact.flat_radius(du));
      t.rate.push_back(law.convergence_rate_at_flat(kinetics, c.force, a, contact.law_flat_radius(du)));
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

  double time_to_reach(const std::vector<double> &time, const std::vector<double> &values, double target)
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
}  // namespace pscreep::calibration
