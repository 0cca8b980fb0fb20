#include "convergence_path.h"

#include "../common/input_error.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pscreep::calibration
{
  ConvergencePath::ConvergencePath(const Eq7TrajectoryCase &c, const Material &material, double convergence_end,
                                   const NormalContactLaw &contact_law, const FlatGeometry &geometry,
                                   unsigned int nodes)
      : kinetics_(material.kinetics(c.temperature, c.film_retardation)), force_(c.force)
  {
    require_positive("convergence end", convergence_end, "m");
    const ContactAtConstantForce contact(c, material, contact_law, geometry);

    // The approach falls as the flat grows, so Delta u >= convergence: search upwards.
    double du_end = convergence_end;
    while (contact.convergence(du_end) < convergence_end)
      {
        du_end *= 1.25;
        if (!(du_end < 0.9 * contact.initial_centre_distance()))
          {
            std::ostringstream m;
            m << "the one-contact model never reaches a centre convergence of " << convergence_end
              << " m before the grain of radius " << c.grain_radius << " m is dissolved";
            throw InputError(m.str());
          }
      }
    const double decades = 8.;
    auto push = [&](double du) {
      const ContactState s = contact.state(du);
      delta_u_.push_back(du);
      radius_.push_back(s.radius);
      flat_.push_back(contact.flat_radius(du));
      law_flat_.push_back(contact.law_flat_radius(du));
      approach_.push_back(s.approach);
      convergence_.push_back(du + s.approach - contact.approach0());
    };
    push(0.);
    for (unsigned int k = 0; k < nodes; ++k) push(du_end * std::pow(10., -decades * (1. - k / (nodes - 1.))));
  }

  std::vector<double> ConvergencePath::cumulative_time(const RateLaw &law) const
  {
    // Trapezoid rule in ln s for t = integral of (s / rate) d ln s; on the first interval
    // [0, s_1] the rate is that at s_1 (s_1 = 1e-8 of the end: a negligible share).
    const std::size_t n = delta_u_.size();
    std::vector<double> t(n, 0.), f(n, 0.);
    for (std::size_t k = 1; k < n; ++k)
      {
        const double v = law.convergence_rate_at_flat(kinetics_, force_, radius_[k], law_flat_[k]);
        if (!(v > 0.)) throw InputError("rate law " + law.description() + " gives a non-positive rate");
        f[k] = delta_u_[k] / v;
      }
    t[1] = f[1];
    for (std::size_t k = 2; k < n; ++k)
      t[k] = t[k - 1] + 0.5 * (f[k] + f[k - 1]) * std::log(delta_u_[k] / delta_u_[k - 1]);
    return t;
  }

  std::vector<double> ConvergencePath::times_to_convergence(const RateLaw &law, const std::vector<double> &levels) const
  {
    const std::vector<double> t = cumulative_time(law);
    std::vector<double> out;
    for (double level : levels)
      {
        // the first node at or beyond the level; linear in (ln Delta u, convergence) before it
        std::size_t k = 1;
        while (k < convergence_.size() && convergence_[k] < level) ++k;
        if (k == convergence_.size() || !(level > 0.))
          {
            out.push_back(level > 0. ? -1. : 0.);
            continue;
          }
        const double c0 = convergence_[k - 1], c1 = convergence_[k];
        const double w = c1 > c0 ? (level - c0) / (c1 - c0) : 1.;
        out.push_back(k == 1 ? w * t[1] : t[k - 1] + w * (t[k] - t[k - 1]));
      }
    return out;
  }

  Eq7Trajectory ConvergencePath::trajectory(const RateLaw &law) const
  {
    Eq7Trajectory tr;
    tr.time = cumulative_time(law);
    tr.delta_u = delta_u_;
    tr.contact_radius = radius_;
    tr.flat_radius = flat_;
    tr.elastic_approach = approach_;
    tr.convergence = convergence_;
    for (std::size_t k = 0; k < radius_.size(); ++k)
      tr.rate.push_back(law.convergence_rate_at_flat(kinetics_, force_, radius_[k], law_flat_[k]));
    return tr;
  }
}  // namespace pscreep::calibration
