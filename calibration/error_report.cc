#include "error_report.h"

#include "convergence_path.h"
#include "effective_flat.h"

#include "../common/hdf5_file.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace pscreep
{
  namespace
  {
    double median_abs(std::vector<double> v)
    {
      for (double &x : v) x = std::abs(x);
      std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
      return v[v.size() / 2];
    }

    LawComparison compare(const CalibrationCase &c, const ContactRunSeries &fem, const ConvergencePath &path,
                          const Material &material, const RateLaw &law, const std::vector<double> &levels,
                          const std::vector<double> &fem_times, const FlatGeometry &geometry)
    {
      LawComparison out;
      // the rate law's flat at the FEM's Delta u: the one-contact model's stressed flat there
      const ContactAtConstantForce model(c.conditions, material, default_contact_law(), geometry);
      const ContactKinetics k = material.kinetics(c.conditions.temperature, c.conditions.film_retardation);
      double worst = -1.;
      for (std::size_t j = 0; j < fem.time.size(); ++j)
        {
          const double r =
            law.convergence_rate_at_flat(k, fem.force, fem.contact_radius[j], model.stressed_flat_radius(fem.delta_u[j]));
          out.rate.push_back(r);
          out.relative_error.push_back(r / fem.dissolution_rate[j] - 1.);
          if (std::abs(out.relative_error.back()) > worst)
            {
              worst = std::abs(out.relative_error.back());
              out.worst_delta_u = fem.delta_u[j];
              out.worst_contact_radius = fem.contact_radius[j];
            }
        }
      out.max_abs_rate_error = worst;
      out.median_abs_rate_error = median_abs(out.relative_error);
      out.trajectory = path.trajectory(law);
      out.time_to_convergence = path.times_to_convergence(law, levels);
      for (std::size_t l = 0; l < levels.size(); ++l)
        {
          const double t = out.time_to_convergence[l];
          out.time_error.push_back(t > 0. && fem_times[l] > 0. ? t / fem_times[l] - 1. : std::nan(""));
        }
      return out;
    }

    std::vector<CaseReport> case_reports(const std::vector<CalibrationCase> &cases,
                                         const std::vector<ContactRunSeries> &series, const Material &material,
                                         const RateLaw &default_law, const RateLaw &calibrated_law,
                                         const std::vector<double> &fractions, const FlatGeometry &geometry)
    {
      std::vector<CaseReport> out;
      for (std::size_t i = 0; i < cases.size(); ++i)
        {
          CaseReport c;
          c.c = cases[i];
          c.fem = series[i];
          const std::vector<double> conv = c.fem.convergence();
          std::vector<double> levels;
          for (double f : fractions) levels.push_back(f * cases[i].conditions.grain_radius);
          for (double l : levels)
            c.fem_time_to_convergence.push_back(l <= conv.back() ? time_to_reach(c.fem.time, conv, l) : -1.);
          c.effective_flat_radius = effective_flat_series(c.c, c.fem, material);
          const ConvergencePath path(c.c.conditions, material, conv.back(), default_contact_law(), geometry);
          c.default_law = compare(c.c, c.fem, path, material, default_law, levels, c.fem_time_to_convergence, geometry);
          c.calibrated_law = compare(c.c, c.fem, path, material, calibrated_law, levels, c.fem_time_to_convergence, geometry);
          out.push_back(std::move(c));
        }
      return out;
    }

    nlohmann::json law_summary(const std::vector<CaseReport> &cases, bool calibrated)
    {
      double max_rate = -1., max_time = -1.;
      std::string worst_rate_case, worst_time_case;
      std::vector<double> medians, time_errors;
      for (const CaseReport &c : cases)
        {
          const LawComparison &l = calibrated ? c.calibrated_law : c.default_law;
          medians.push_back(l.median_abs_rate_error);
          if (l.max_abs_rate_error > max_rate) max_rate = l.max_abs_rate_error, worst_rate_case = c.c.id();
          for (double e : l.time_error)
            if (!std::isnan(e))
              {
                time_errors.push_back(e);
                if (std::abs(e) > max_time) max_time = std::abs(e), worst_time_case = c.c.id();
              }
        }
      nlohmann::json j = {{"max_abs_rate_error", max_rate},
                          {"median_abs_rate_error", medians.empty() ? 0. : median_abs(medians)},
                          {"worst_rate_case", worst_rate_case}};
      if (!time_errors.empty())
        j.update({{"max_abs_time_error", max_time},
                  {"median_abs_time_error", median_abs(time_errors)},
                  {"worst_time_case", worst_time_case}});
      return j;
    }

    nlohmann::json finite_or_null(const std::vector<double> &v)
    {
      nlohmann::json a = nlohmann::json::array();
      for (double x : v) a.push_back(std::isfinite(x) && x >= 0. ? nlohmann::json(x) : nlohmann::json(nullptr));
      return a;
    }
    nlohmann::json errors_or_null(const std::vector<double> &v)
    {
      nlohmann::json a = nlohmann::json::array();
      for (double x : v) a.push_back(std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr));
      return a;
    }

    const std::vector<std::pair<std::string, const LawComparison CaseReport::*>> laws = {
      {"eq7_default", &CaseReport::default_law}, {"eq7_calibrated", &CaseReport::calibrated_law}};

    nlohmann::json cases_json(const std::vector<CaseReport> &cases)
    {
      nlohmann::json out = nlohmann::json::array();
      for (const CaseReport &c : cases)
        {
          nlohmann::json cj = {{"id", c.c.id()},
                               {"family", family_name(c.c.conditions.family)},
                               {"grain_radius", c.c.conditions.grain_radius},
                               {"force", c.c.conditions.force},
                               {"initial_flat_radius", c.c.conditions.initial_flat_radius},
                               {"temperature", c.c.conditions.temperature},
                               {"film_retardation", c.c.conditions.film_retardation},
                               {"fem_final_delta_u", c.fem.delta_u.back()},
                               {"fem_final_convergence", c.fem.convergence().back()},
                               {"fem_final_time", c.fem.time.back()},
                               {"fem_time_to_convergence", finite_or_null(c.fem_time_to_convergence)}};
          for (const auto &[name, member] : laws)
            {
              const LawComparison &l = c.*member;
              cj[name] = {{"max_abs_rate_error", l.max_abs_rate_error},
                          {"median_abs_rate_error", l.median_abs_rate_error},
                          {"worst_at_delta_u", l.worst_delta_u},
                          {"worst_at_contact_radius", l.worst_contact_radius},
                          {"time_to_convergence", finite_or_null(l.time_to_convergence)},
                          {"time_error", errors_or_null(l.time_error)}};
            }
          out.push_back(cj);
        }
      return out;
    }

    void write_cases_h5(const std::vector<CaseReport> &cases, const std::string &root, HDF5File &h5)
    {
      for (const CaseReport &c : cases)
        {
          const std::string g = root + "/" + c.c.id();
          c.fem.write(h5, g + "/fem");
          h5.write(g + "/fem/convergence", c.fem.convergence(), "m");
          h5.write(g + "/fem/effective_flat_radius", c.effective_flat_radius, "m");
          h5.write(g + "/fem_time_to_convergence", c.fem_time_to_convergence, "s");
          for (const auto &[name, member] : laws)
            {
              const LawComparison &l = c.*member;
              h5.write(g + "/" + name + "/rate", l.rate, "m/s");
              h5.write(g + "/" + name + "/relative_rate_error", l.relative_error, "1");
              h5.write(g + "/" + name + "/trajectory/time", l.trajectory.time, "s");
              h5.write(g + "/" + name + "/trajectory/delta_u", l.trajectory.delta_u, "m");
              h5.write(g + "/" + name + "/trajectory/convergence", l.trajectory.convergence, "m");
              h5.write(g + "/" + name + "/trajectory/contact_radius", l.trajectory.contact_radius, "m");
              h5.write(g + "/" + name + "/time_to_convergence", l.time_to_convergence, "s");
            }
          h5.write_attribute(g, "grain_radius", std::to_string(c.c.conditions.grain_radius));
        }
    }

    std::string pct(double x)  // signed relative error
    {
      if (!std::isfinite(x)) return "-";
      std::ostringstream o;
      o << std::showpos << std::fixed << std::setprecision(1) << 100. * x << "%";
      return o.str();
    }
    std::string abs_pct(double x)  // magnitude of a relative error
    {
      std::ostringstream o;
      o << std::fixed << std::setprecision(1) << 100. * x << "%";
      return o.str();
    }

    void summary_table(std::ostringstream &s, const nlohmann::json &m)
    {
      s << "| law | max abs time error | median abs time error | worst case (time) | max abs rate error | "
           "median abs rate error | worst case (rate) |\n| --- | --- | --- | --- | --- | --- | --- |\n";
      for (const auto &[name, member] : laws)
        {
          const auto &l = m[name];
          auto get = [&](const char *key) { return l.contains(key) ? abs_pct(l[key].get<double>()) : "-"; };
          s << "| " << name << " | " << get("max_abs_time_error") << " | " << get("median_abs_time_error") << " | "
            << (l.contains("worst_time_case") ? l["worst_time_case"].get<std::string>() : "-") << " | "
            << get("max_abs_rate_error") << " | " << get("median_abs_rate_error") << " | "
            << l["worst_rate_case"].get<std::string>() << " |\n";
        }
    }

    void case_tables(std::ostringstream &s, const std::vector<CaseReport> &cases, const std::vector<double> &fractions)
    {
      s << "Time to reach each level of total centre convergence: t_FEM, and the error of the one-contact model "
           "(eq. 7 + Digby + the flat geometry) with the default and the calibrated law.\n\n| case |";
      for (double f : fractions) s << " t_FEM at " << f << " R [s] | default at " << f << " R | calibrated at " << f << " R |";
      s << "\n| --- |";
      for (std::size_t l = 0; l < 3 * fractions.size(); ++l) s << " --- |";
      s << "\n";
      for (const CaseReport &c : cases)
        {
          s << "| " << c.c.id() << " |";
          for (std::size_t l = 0; l < fractions.size(); ++l)
            {
              if (c.fem_time_to_convergence[l] < 0.) s << " - |";
              else s << " " << std::setprecision(4) << c.fem_time_to_convergence[l] << " |";
              s << " " << pct(c.default_law.time_error[l]) << " | " << pct(c.calibrated_law.time_error[l]) << " |";
            }
          s << "\n";
        }
      s << "\nRate error (diagnostic): eq. 7 evaluated at the FEM's own stressed radius a and force N.\n\n"
        << "| case | default: max | default: median | calibrated: max | calibrated: median | worst (calibrated) at Delta u / R |\n"
        << "| --- | --- | --- | --- | --- | --- |\n";
      for (const CaseReport &c : cases)
        s << "| " << c.c.id() << " | " << abs_pct(c.default_law.max_abs_rate_error) << " | "
          << abs_pct(c.default_law.median_abs_rate_error) << " | " << abs_pct(c.calibrated_law.max_abs_rate_error)
          << " | " << abs_pct(c.calibrated_law.median_abs_rate_error) << " | " << std::setprecision(3)
          << c.calibrated_law.worst_delta_u / c.c.conditions.grain_radius << " |\n";
    }
  }  // namespace

  ErrorReport make_error_report(const std::vector<CalibrationCase> &cases, const std::vector<ContactRunSeries> &series,
                                const std::vector<CalibrationCase> &validation_cases,
                                const std::vector<ContactRunSeries> &validation_series, const Material &material,
                                const RateLaw &default_law, const RateLaw &calibrated_law,
                                const std::vector<double> &fractions, const FlatGeometry &geometry)
  {
    ErrorReport r;
    r.convergence_fractions = fractions;
    r.cases = case_reports(cases, series, material, default_law, calibrated_law, fractions, geometry);
    r.validation =
      case_reports(validation_cases, validation_series, material, default_law, calibrated_law, fractions, geometry);
    return r;
  }

  void write_error_report_h5(const ErrorReport &r, HDF5File &h5)
  {
    h5.write("/convergence_fractions", r.convergence_fractions, "1");
    write_cases_h5(r.cases, "/cases", h5);
    write_cases_h5(r.validation, "/validation_cases", h5);
  }

  nlohmann::json error_report_summary(const ErrorReport &r)
  {
    nlohmann::json j;
    j["convergence_fractions_of_R"] = r.convergence_fractions;
    j["matrix"] = {{"eq7_default", law_summary(r.cases, false)}, {"eq7_calibrated", law_summary(r.cases, true)}};
    if (!r.validation.empty())
      j["validation"] = {{"eq7_default", law_summary(r.validation, false)},
                         {"eq7_calibrated", law_summary(r.validation, true)}};
    j["cases"] = cases_json(r.cases);
    j["validation_cases"] = cases_json(r.validation);
    j["units"] = {{"time", "s"}, {"convergence", "m"}, {"delta_u", "m"}, {"contact_radius", "m"},
                  {"errors", "relative (eq7/FEM - 1)"}};
    return j;
  }

  std::string error_report_markdown(const ErrorReport &r, const nlohmann::json &summary,
                                    const std::string &default_law, const std::string &calibrated_law,
                                    const std::string &geometry)
  {
    std::ostringstream s;
    s << "# Eq. 7 error report\n\n"
      << "How far the aggregate's one-contact model (eq. 7 + Digby + the flat geometry) is from the finite-element "
         "contact. Errors are relative: model / FEM - 1 (a positive time error: the model is late). How to read "
         "this report: docs/calibration.md.\n\n"
      << "- default law: " << default_law << "\n- calibrated law: " << calibrated_law
      << "\n- flat geometry: " << geometry << "\n\n"
      << "## Summary over the fitted matrix (" << r.cases.size() << " cases)\n\n";
    summary_table(s, summary["matrix"]);
    if (!r.validation.empty())
      {
        s << "\n## Summary over the held-out validation cases (" << r.validation.size() << " cases, never fitted)\n\n";
        summary_table(s, summary["validation"]);
      }
    s << "\n## Fitted cases\n\n";
    case_tables(s, r.cases, r.convergence_fractions);
    if (!r.validation.empty())
      {
        s << "\n## Held-out validation cases\n\n";
        case_tables(s, r.validation, r.convergence_fractions);
      }
    s << "\n## Figures\n\n"
      << "![time error vs convergence](time_error_vs_convergence.png)\n\n"
      << "![rate error vs a](rate_error_vs_a.png)\n\n![rate error vs Delta u](rate_error_vs_delta_u.png)\n";
    return s.str();
  }
}  // namespace pscreep
