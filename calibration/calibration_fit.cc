#include "calibration_fit.h"

#include "calibrated_law.h"
#include "convergence_time_fit.h"

#include "../common/hdf5_file.h"
#include "../common/input_error.h"
#include "../common/run_directory.h"

namespace pscreep::calibration
{
  namespace
  {
    bool fits_rates(const CalibrationParameters &s) { return objective_name(s.fit) == "dissolution rate"; }
  }  // namespace

  std::string objective_name(const Eq7FitParameters &fit)
  {
    return fit.objective == Eq7FitParameters::Objective::dissolution_rate ? "dissolution rate" : "convergence time";
  }

  CalibrationFit fit_calibration(const CalibrationParameters &s, const std::vector<ContactRunSeries> &series)
  {
    if (series.size() < s.cases.size()) throw InputError("calibration fit: fewer FEM series than calibration cases");
    CalibrationFit out;
    if (fits_rates(s))
      {
        std::vector<RateSample> samples;
        for (std::size_t i = 0; i < s.cases.size(); ++i)
          for (const RateSample &r : fit_samples(s.cases[i], series[i], s.material, s.samples_per_case))
            {
              samples.push_back(r);
              out.case_index.push_back(double(i));
              out.abscissa.push_back(r.radius);
              out.fem_value.push_back(r.rate);
            }
        out.fit = fit_eq7(samples, s.fit);
        return out;
      }
    std::vector<ConvergenceTimes> data;
    for (std::size_t i = 0; i < s.cases.size(); ++i)
      {
        data.push_back(convergence_times(s.cases[i], series[i], s.material, s.samples_per_case,
                                         s.fit.logarithmic_levels, default_contact_law(), s.flat_geometry()));
        out.case_index.insert(out.case_index.end(), data.back().levels.size(), double(i));
        out.abscissa.insert(out.abscissa.end(), data.back().levels.begin(), data.back().levels.end());
        out.fem_value.insert(out.fem_value.end(), data.back().fem_times.begin(), data.back().fem_times.end());
      }
    out.fit = fit_eq7_to_convergence_times(data, s.fit);
    return out;
  }

  nlohmann::json fit_provenance(const CalibrationParameters &s, const std::vector<ContactRunSeries> &series)
  {
    nlohmann::json cases = nlohmann::json::array(), held_out = nlohmann::json::array();
    for (const CalibrationCase &c : s.cases) cases.push_back(c.id());
    for (const CalibrationCase &c : s.validation_cases) held_out.push_back(c.id());
    return {{"code_version", code_version()},
            {"created_utc", utc_timestamp()},
            {"fem", series.empty() ? "" : series.front().fem_description},
            {"objective", objective_name(s.fit)},
            {"level_spacing", s.fit.logarithmic_levels ? "logarithmic" : "linear"},
            {"cases", cases},
            {"validation_cases", held_out},
            {"samples_per_case", s.samples_per_case}};
  }

  void write_fit_data(const CalibrationParameters &s, const CalibrationFit &f, HDF5File &h5)
  {
    if (fits_rates(s))
      {
        h5.write("/fit_samples/contact_radius", f.abscissa, "m");
        h5.write("/fit_samples/fem_rate", f.fem_value, "m/s");
        h5.write("/fit_samples/case_index", f.case_index, "1");
        h5.write("/fit_samples/residual_ln_rate", f.fit.residuals, "1");
      }
    else
      {
        h5.write("/fit_levels/convergence", f.abscissa, "m");
        h5.write("/fit_levels/fem_time", f.fem_value, "s");
        h5.write("/fit_levels/case_index", f.case_index, "1");
        h5.write("/fit_levels/residual_ln_time", f.fit.residuals, "1");
      }
  }
}  // namespace pscreep::calibration
