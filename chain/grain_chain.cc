#include "grain_chain.h"

#include "../common/input_error.h"

#include <cmath>

namespace pscreep::chain
{
  void ChainSetup::validate() const
  {
    if (n_grains < 1) throw_out_of_range("Chain/Number of grains", n_grains, ">= 1");
    require_positive("Chain/Grain radius", radius, "m");
    if (!(initial_flat_grain_grain >= 0. && initial_flat_grain_grain < radius))
      throw_out_of_range("Chain/Initial grain-grain flat radius", initial_flat_grain_grain,
                         "in [0, grain radius) = [0, " + format_number(radius) + ") m");
    if (!(initial_flat_grain_wall >= 0. && initial_flat_grain_wall < radius))
      throw_out_of_range("Chain/Initial grain-wall flat radius", initial_flat_grain_wall,
                         "in [0, grain radius) = [0, " + format_number(radius) + ") m");
    require_positive("Conditions/Pressure", pressure, "Pa");
  }

  GrainChain::GrainChain(const ChainSetup &setup, const Material &material, const NormalContactLaw &contact_law,
                         const FlatGeometry &geometry)
      : setup_(setup), contact_law_(contact_law), geometry_(geometry)
  {
    setup_.validate();
    auto make = [&](ContactFamily f, double a0) {
      const FamilyContact c = FamilyContact::identical_grains(f, setup_.radius);
      return Family{c, c.contact_modulus(material), c.equivalent_radius(), a0, c.centre_distance(a0)};
    };
    grains_ = make(ContactFamily::grain_grain, setup_.initial_flat_grain_grain);
    wall_ = make(ContactFamily::grain_wall, setup_.initial_flat_grain_wall);
    const double r = setup_.radius;
    const std::vector<double> zero(n_contacts(), 0.);
    L0_ = wall_distance(zero, 4. * r * r * setup_.pressure, nullptr);
  }

  double GrainChain::wall_distance(const std::vector<double> &delta_u, double force, ChainState *out) const
  {
    double L = 0.;
    if (out)
      {
        out->flat_radius.resize(n_contacts());
        out->cap_flat_radius.resize(n_contacts());
        out->contacts.resize(n_contacts());
      }
    for (std::size_t i = 0; i < n_contacts(); ++i)
      {
        const Family &f = family(i);
        const double h0 = f.h0 - delta_u[i];
        if (!(h0 > 0.)) throw ConvergenceError("contact " + std::to_string(i) + " has dissolved through the grain");
        const double a0_cap = f.contact.flat_radius(h0),
                     a0 = geometry_.elastic_flat_radius(a0_cap, f.a0_start, delta_u[i]);
        const ContactState c = contact_law_.state_from_force(f.E_star, f.r_ij, a0, force);
        L += h0 - c.approach;
        if (out)
          {
            out->flat_radius[i] = a0;
            out->cap_flat_radius[i] = a0_cap;
            out->contacts[i] = c;
          }
      }
    return L;
  }

  ChainState GrainChain::equilibrium(const std::vector<double> &delta_u) const
  {
    const double r = setup_.radius, p = setup_.pressure;
    ChainState s;
    double N = 4. * r * r * p;
    if (setup_.loading == ChainLoading::isostatic)
      {
        // g(N) = N - 4 r^2 p (L(N)/L0)^2 = 0; L decreases with N, so g is increasing and
        // Newton from the oedometric force converges monotonically. dL/dN = -sum 1/k_i.
        bool converged = false;
        for (int it = 0; it < 50; ++it)
          {
            ChainState tmp;
            const double L = wall_distance(delta_u, N, &tmp);
            double compliance = 0.;
            for (const auto &c : tmp.contacts) compliance += 1. / c.stiffness;
            const double g = N - 4. * r * r * p * (L / L0_) * (L / L0_);
            const double dg = 1. + 8. * r * r * p * L / (L0_ * L0_) * compliance;
            const double dN = -g / dg;
            N += dN;
            if (std::abs(dN) <= 1e-14 * N)
              {
                converged = true;
                break;
              }
          }
        if (!converged) throw ConvergenceError("isostatic chain force balance did not converge in 50 Newton steps");
      }
    s.force = N;
    s.wall_distance = wall_distance(delta_u, N, &s);
    s.strain = 1. - s.wall_distance / L0_;
    set_stressed_radii(s);
    return s;
  }

  void GrainChain::set_stressed_radii(ChainState &s) const
  {
    for (std::size_t i = 0; i < n_contacts(); ++i)
      {
        const Family &f = family(i);
        s.contacts[i].radius = geometry_.stressed_radius(
          s.cap_flat_radius[i], f.a0_start, s.flat_radius[i], s.contacts[i].radius,
          [&](double flat) { return contact_law_.state_from_force(f.E_star, f.r_ij, flat, s.force).radius; });
      }
  }

  void GrainChain::convergence_rates(const ChainState &state, const ContactKinetics &kinetics, const RateLaw &law,
                                     std::vector<double> &rates) const
  {
    rates.resize(n_contacts());
    for (std::size_t i = 0; i < n_contacts(); ++i)
      rates[i] = law.convergence_rate_at_flat(kinetics, state.force, state.contacts[i].radius,
                                              geometry_.law_flat_radius(state.cap_flat_radius[i], family(i).a0_start));
  }
}  // namespace pscreep::chain
