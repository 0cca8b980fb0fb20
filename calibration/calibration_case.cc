#include "calibration_case.h"

#include "../common/hdf5_file.h"
#include "../common/input_error.h"

#include <cmath>
#include <sstream>

namespace pscreep::calibration
{
  std::string CalibrationCase::id() const
  {
    const Eq7TrajectoryCase &c = conditions;
    std::ostringstream s;
    s << (c.family == ContactFamily::grain_grain ? "gg" : "gw") << "_R" << c.grain_radius << "_N" << c.force << "_a0"
      << c.initial_flat_radius << "_T" << c.temperature << "_fr" << c.film_retardation;
    return s.str();
  }

  std::vector<double> ContactRunSeries::convergence() const
  {
    std::vector<double> c(delta_u.size());
    for (std::size_t i = 0; i < c.size(); ++i) c[i] = delta_u[i] + elastic_approach[i] - elastic_approach.front();
    return c;
  }

  void ContactRunSeries::write(HDF5File &h5, const std::string &g) const
  {
    h5.write(g + "/time", time, "s");
    h5.write(g + "/delta_u", delta_u, "m");
    h5.write(g + "/contact_radius", contact_radius, "m");
    h5.write(g + "/flat_radius", flat_radius, "m");
    h5.write(g + "/elastic_approach", elastic_approach, "m");
    h5.write(g + "/dissolution_rate", dissolution_rate, "m/s");
    h5.write(g + "/mean_dissolution_rate", mean_dissolution_rate, "m/s");
    h5.write(g + "/force", {force}, "N");
    h5.write_attribute(g, "fem_description", fem_description);
  }

  ContactRunSeries ContactRunSeries::read(const HDF5File &h5, const std::string &g)
  {
    ContactRunSeries s;
    s.time = h5.read(g + "/time");
    s.delta_u = h5.read(g + "/delta_u");
    s.contact_radius = h5.read(g + "/contact_radius");
    s.flat_radius = h5.read(g + "/flat_radius");
    s.elastic_approach = h5.read(g + "/elastic_approach");
    s.dissolution_rate = h5.read(g + "/dissolution_rate");
    s.mean_dissolution_rate = h5.read(g + "/mean_dissolution_rate");
    s.force = h5.read(g + "/force").at(0);
    s.fem_description = h5.read_attribute(g, "fem_description");
    return s;
  }

  void ContactRunSeries::validate(const std::string &what) const
  {
    const std::size_t n = time.size();
    if (n < 2 || delta_u.size() != n || contact_radius.size() != n || flat_radius.size() != n ||
        elastic_approach.size() != n || dissolution_rate.size() != n || mean_dissolution_rate.size() != n)
      throw InputError(what + ": incomplete time series (" + std::to_string(n) + " steps)");
    for (std::size_t i = 0; i < n; ++i)
      {
        if (!(dissolution_rate[i] > 0.) || !(contact_radius[i] > 0.))
          throw InputError(what + ": non-positive rate or contact radius at step " + std::to_string(i));
        for (const double x : {time[i], delta_u[i], contact_radius[i], flat_radius[i], elastic_approach[i],
                               dissolution_rate[i], mean_dissolution_rate[i]})
          if (!std::isfinite(x))
            throw InputError(what + ": a value that is not a finite number at step " + std::to_string(i));
        if (i > 0 && !(time[i] > time[i - 1]))
          throw InputError(what + ": the time does not increase at step " + std::to_string(i));
      }
    if (!(force > 0.)) throw InputError(what + ": non-positive force");
  }

  std::vector<double> rate_of_change(const std::vector<double> &t, const std::vector<double> &y)
  {
    const std::size_t n = t.size();
    std::vector<double> r(n, 0.);
    if (n < 2) return r;
    r.front() = (y[1] - y[0]) / (t[1] - t[0]);
    r.back() = (y[n - 1] - y[n - 2]) / (t[n - 1] - t[n - 2]);
    for (std::size_t i = 1; i + 1 < n; ++i) r[i] = (y[i + 1] - y[i - 1]) / (t[i + 1] - t[i - 1]);
    return r;
  }

  std::vector<CalibrationCase> case_matrix(const std::vector<ContactFamily> &families,
                                           const std::vector<double> &grain_radii, const std::vector<double> &forces,
                                           const std::vector<double> &initial_flats,
                                           const std::vector<double> &temperatures,
                                           const std::vector<double> &film_retardations)
  {
    std::vector<CalibrationCase> cases;
    for (ContactFamily f : families)
      for (double R : grain_radii)
        for (double N : forces)
          for (double a0 : initial_flats)
            for (double T : temperatures)
              for (double fr : film_retardations)
                {
                  CalibrationCase c;
                  c.conditions.family = f;
                  c.conditions.grain_radius = R;
                  c.conditions.force = N;
                  c.conditions.initial_flat_radius = a0;
                  c.conditions.temperature = T;
                  c.conditions.film_retardation = fr;
                  cases.push_back(c);
                }
    return cases;
  }
}  // namespace pscreep::calibration
