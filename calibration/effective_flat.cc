#include "effective_flat.h"

namespace pscreep::calibration
{
  double effective_flat_radius(const NormalContactLaw &law, double E_star, double r_ij, double force, double approach)
  {
    auto approach_at = [&](double a0) { return law.state_from_force(E_star, r_ij, a0, force).approach; };
    if (!(approach < approach_at(0.))) return 0.;
    // Bracket [lo, hi] with approach_at(lo) > approach >= approach_at(hi), then bisect.
    double lo = 0., hi = law.state_from_force(E_star, r_ij, 0., force).radius;
    while (approach_at(hi) > approach) lo = hi, hi *= 2.;
    for (int k = 0; k < 80 && hi - lo > 1e-15 * hi; ++k)
      {
        const double mid = 0.5 * (lo + hi);
        (approach_at(mid) > approach ? lo : hi) = mid;
      }
    return 0.5 * (lo + hi);
  }

  std::vector<double> effective_flat_series(const CalibrationCase &c, const ContactRunSeries &fem,
                                            const Material &material, const NormalContactLaw &law)
  {
    const ContactAtConstantForce model(c.conditions, material, law);
    const FamilyContact contact = FamilyContact::identical_grains(c.conditions.family, c.conditions.grain_radius);
    const double E_star = contact.contact_modulus(material), r_ij = contact.equivalent_radius();
    std::vector<double> a0;
    for (double dh : fem.elastic_approach)
      a0.push_back(
        effective_flat_radius(law, E_star, r_ij, fem.force, model.approach0() + dh - fem.elastic_approach.front()));
    return a0;
  }
}  // namespace pscreep::calibration
