// One case of the calibration matrix and the FEM time series the calibration needs from it.
#pragma once

#include "eq7_trajectory.h"

#include <functional>
#include <string>
#include <vector>

namespace pscreep
{
  class HDF5File;
}  // namespace pscreep

namespace pscreep::calibration
{
  struct CalibrationCase
  {
    Eq7TrajectoryCase conditions;  // family, R, N, a0, T, f_r
    /// Stable name from the conditions, e.g. "gg_R4e-05_N0.5_a00_T873_fr1": the cache file name.
    std::string id() const;
  };

  /// What one contact-FEM evolution gives the calibration (SI units; one entry per step).
  struct ContactRunSeries
  {
    std::vector<double> time;              // s
    std::vector<double> delta_u;           // dissolved thickness of the contact (both sides), m
    std::vector<double> contact_radius;    // stressed radius a, m
    std::vector<double> flat_radius;       // a0 of the dissolved flat, m
    std::vector<double> elastic_approach;  // Delta h, m
    /// d(Delta u)/dt of the FEM, m/s: the rate at which the unloaded centre distance h0
    /// falls (what eq. 7 predicts and the DEM integrates), by central differences of Delta u(t).
    std::vector<double> dissolution_rate;
    /// Mean dissolution rate over the stressed disc, integral of J dA / (rho_s pi a^2), m/s
    /// (equal to d(Delta u)/dt only when the contact dissolves uniformly; reported, not fitted).
    std::vector<double> mean_dissolution_rate;
    double force = 0.;            // N, N (constant)
    std::string fem_description;  // mesh and tolerances, for the provenance

    /// Centre convergence since t = 0: Delta u + Delta h - Delta h(0), m (what the aggregate feels).
    std::vector<double> convergence() const;

    void write(HDF5File &h5, const std::string &group) const;
    static ContactRunSeries read(const HDF5File &h5, const std::string &group);
    /// Throws InputError if the series is unusable (empty, lengths differ, rates <= 0).
    void validate(const std::string &what) const;
  };

  /// Runs one contact evolution (the FEM in production; tests may pass any model).
  using CaseRunner = std::function<ContactRunSeries(const CalibrationCase &)>;

  /// dy/dt by central differences on the (non-uniform) samples, one-sided at the ends.
  std::vector<double> rate_of_change(const std::vector<double> &t, const std::vector<double> &y);

  /// The Cartesian product of the lists, in a fixed order (family, R, N, a0, T, f_r).
  std::vector<CalibrationCase> case_matrix(const std::vector<ContactFamily> &families,
                                           const std::vector<double> &grain_radii, const std::vector<double> &forces,
                                           const std::vector<double> &initial_flats,
                                           const std::vector<double> &temperatures,
                                           const std::vector<double> &film_retardations);
}  // namespace pscreep::calibration
