// The one-contact creep law: the rate at which two grain centres converge by dissolution,
// d(Delta u)/dt, as a function of the contact force and the stressed contact radius
// (docs/physics.md, eq. 7 and "Rate laws"). The chain and the DEM depend only on this
// interface. Laws are plugins (common/plugin_registry.h) chosen by `Rate law/Model`
// (default eq7, laws/eq7_rate_law.h).
#pragma once

#include "flat_geometry.h"
#include "material.h"
#include "plugin_registry.h"

#include <memory>
#include <string>
#include <vector>

namespace pscreep
{
  /// Where a (calibrated) law is known to hold: the ranges of the FEM cases it was fitted to.
  /// `known == false`: no limits.
  struct ValidityRanges
  {
    bool known = false;
    double temperature[2] = {0., 0.};       // K
    double film_retardation[2] = {0., 0.};  // -
    double grain_radius[2] = {0., 0.};      // m (radius R of the FEM grain)
    double contact_radius[2] = {0., 0.};    // a, m
    double mean_stress[2] = {0., 0.};       // N/(pi a^2), Pa

    /// Conditions (T, f_r, grain radius) outside the ranges, as readable text (empty if
    /// inside or if no ranges are known).
    std::vector<std::string> conditions_outside(double T, double fr, double grain_radius) const;
    /// Whether a contact state (N, a) lies outside the ranges of contact radius and mean stress.
    bool contact_outside(double force, double radius) const;
  };

  class RateLaw
  {
  public:
    virtual ~RateLaw() = default;
    /// d(Delta u)/dt in m/s of a contact carrying the (effective) normal force N (N) over the
    /// stressed radius a (m), with the kinetics of its temperature and film.
    virtual double convergence_rate(const ContactKinetics &kinetics, double force, double radius) const = 0;
    /// The same for a contact whose stressed radius a is Digby's with the flat a0 = `flat_radius`
    /// (m; the flat geometry's stressed flat, common/flat_geometry.h). The DEM, the chain and the
    /// calibration call this one; a law that does not depend on a0 (eq. 7) keeps the default.
    virtual double convergence_rate_at_flat(const ContactKinetics &kinetics, double force, double radius,
                                            double flat_radius) const
    {
      (void)flat_radius;
      return convergence_rate(kinetics, force, radius);
    }
    /// One line describing the law and its coefficients (written to the outputs).
    virtual std::string description() const = 0;
    /// The name it is registered under (`Rate law/Model`); empty: not a registered law.
    virtual std::string name() const { return ""; }
    /// Its numeric parameters as (entry of section "Rate law", value): with name(), what builds
    /// it again (rate_law_json, rate_law_from_json).
    virtual PluginParameterValues parameters() const { return {}; }
    /// The subset of parameters() a calibration fits (each > 0, fitted in ln).
    virtual PluginParameterValues coefficients() const { return {}; }

    /// Where the law holds (set by a law read from a calibrated file; unknown otherwise).
    ValidityRanges validity;
    /// What a run does when its conditions leave the validity ranges: "warn" or "refuse".
    std::string validity_policy = "warn";
    /// Where the law's coefficients come from (for messages and outputs).
    std::string source = "default coefficients";
    /// The flat geometry a calibrated law was fitted with (null: none, e.g. coefficients from
    /// the input): a run must use it (run_flat_geometry, common/flat_geometry.h).
    std::shared_ptr<const FlatGeometry> flat_geometry;
  };

  using RateLawRegistry = PluginRegistry<RateLaw>;

  /// Checks a run's conditions against the law's validity ranges: with policy "refuse" an
  /// InputError, with "warn" one warning line per violation on stderr (if `print_warnings`: one
  /// process of several that run the same pack prints them). Returns the violations (for the
  /// run's summary).
  std::vector<std::string> check_rate_law_validity(const RateLaw &law, double T, double fr, double grain_radius,
                                                   bool print_warnings = true);

  /// Section "Rate law": Model (default eq7), Validity check and the parameters of every
  /// registered law, bound to the members.
  struct RateLawParameters
  {
    LawChoice<RateLaw> law{"eq7"};
    std::string validity_check = "warn";
    void add_parameters(dealii::ParameterHandler &prm);
  };
  /// Builds the law that `Rate law/Model` names.
  std::unique_ptr<RateLaw> create_rate_law(const RateLawParameters &parameters);
  /// A law as {"model": name, <parameter key>: value, ...} (common/plugin_json.h), and back.
  nlohmann::json rate_law_json(const RateLaw &law);
  std::unique_ptr<RateLaw> rate_law_from_json(const nlohmann::json &entry, const std::string &what);
  /// The value of the law's parameter `entry`; InputError if it has none.
  double rate_law_parameter(const RateLaw &law, const std::string &entry);
  /// The same law with the parameters `values` (entry, value) changed, through that round trip.
  std::unique_ptr<RateLaw> rate_law_with(const RateLaw &law, const PluginParameterValues &values);
}  // namespace pscreep

#define PSCREEP_REGISTER_RATE_LAW(Class, name, description) \
  PSCREEP_REGISTER_PLUGIN(::pscreep::RateLaw, Class, name, description)
