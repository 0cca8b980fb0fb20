#include "error_report.h"

#include "convergence_path.h"
#include "effective_flat.h"

#include "../common/hdf5_file.h"
#include "../common/input_error.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

namespace pscreep::calibration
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
      // the rate law's flat at the FEM's Delta u: the one-contact model's law flat there
      const ContactAtConstantForce model(c.conditions, material, default_contact_law(), geometry);
      const ContactKinetics k = material.kinetics(c.conditions.temperature, c.conditions.film_retardation);
      double worst = -1.;
      for (std::size_t j = 0; j < fem.time.size(); ++j)
        {
          const double r =
            law.convergence_rate_at_flat(k, fem.force, fem.contact_radius[j], model.law_flat_radius(fem.delta_u[j]));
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
                                         const std::vector<ReportedLaw> &laws, const std::vector<double> &fractions)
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
          // one path per geometry: laws of the same geometry share it
          std::map<std::string, ConvergencePath> paths;
          for (const ReportedLaw &l : laws)
            {
              const std::string geometry = l.geometry->description();
              if (!paths.count(geometry))
                paths.emplace(
                  geometry, ConvergencePath(c.c.conditions, material, conv.back(), default_contact_law(), *l.geometry));
              c.laws.push_back(compare(c.c, c.fem, paths.at(geometry), material, *l.law, levels,
                                       c.fem_time_to_convergence, *l.geometry));
            }
          out.push_back(std::move(c));
        }
      return out;
    }

    // Over the cases, each level apart: max and median of |time error| and the cases that reach it.
    nlohmann::json per_level_summary(const std::vector<CaseReport> &cases, std::size_t law,
                                     const std::vector<double> &fractions)
    {
      nlohmann::json out = nlohmann::json::array();
      for (std::size_t level = 0; level < fractions.size(); ++level)
        {
          std::vector<double> errors;
          for (const CaseReport &c : cases)
            if (!std::isnan(c.laws[law].time_error[level])) errors.push_back(c.laws[law].time_error[level]);
          nlohmann::json j = {{"convergence_fraction_of_R", fractions[level]}, {"cases", errors.size()}};
          j["max_abs_time_error"] = nullptr;
          j["median_abs_time_error"] = nullptr;
          if (!errors.empty())
            {
              double max = 0.;
              for (double e : errors) max = std::max(max, std::abs(e));
              j["max_abs_time_error"] = max;
              j["median_abs_time_error"] = median_abs(errors);
            }
          out.push_back(j);
        }
      return out;
    }

    nlohmann::json law_summary(const std::vector<CaseReport> &cases, std::size_t law,
                               const std::vector<double> &fractions)
    {
      double max_rate = -1., max_time = -1.;
      std::string worst_rate_case, worst_time_case;
      std::vector<double> medians, time_errors;
      for (const CaseReport &c : cases)
        {
          const LawComparison &l = c.laws[law];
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
      j["per_level"] = per_level_summary(cases, law, fractions);
      return j;
    }

    // `matrix` or `validation`: one block per law.
    nlohmann::json laws_summary(const ErrorReport &r, const std::vector<CaseReport> &cases)
    {
      nlohmann::json j = nlohmann::json::object();
      for (std::size_t l = 0; l < r.laws.size(); ++l) j[r.laws[l].key] = law_summary(cases, l, r.convergence_fractions);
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

    nlohmann::json cases_json(const std::vector<ReportedLaw> &laws, const std::vector<CaseReport> &cases)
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
          for (std::size_t k = 0; k < laws.size(); ++k)
            {
              const LawComparison &l = c.laws[k];
              cj[laws[k].key] = {{"max_abs_rate_error", l.max_abs_rate_error},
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

    void write_cases_h5(const std::vector<ReportedLaw> &laws, const std::vector<CaseReport> &cases,
                        const std::string &root, HDF5File &h5)
    {
      for (const CaseReport &c : cases)
        {
          const std::string g = root + "/" + c.c.id();
          c.fem.write(h5, g + "/fem");
          h5.write(g + "/fem/convergence", c.fem.convergence(), "m");
          h5.write(g + "/fem/effective_flat_radius", c.effective_flat_radius, "m");
          h5.write(g + "/fem_time_to_convergence", c.fem_time_to_convergence, "s");
          for (std::size_t k = 0; k < laws.size(); ++k)
            {
              const LawComparison &l = c.laws[k];
              const std::string &name = laws[k].key;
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

    void summary_table(std::ostringstream &s, const std::vector<ReportedLaw> &laws, const nlohmann::json &m)
    {
      s << "| law | max abs time error | median abs time error | worst case (time) | max abs rate error | "
           "median abs rate error | worst case (rate) |\n| --- | --- | --- | --- | --- | --- | --- |\n";
      for (const ReportedLaw &law : laws)
        {
          const std::string &name = law.key;
          const auto &l = m[name];
          auto get = [&](const char *key) { return l.contains(key) ? abs_pct(l[key].get<double>()) : "-"; };
          s << "| " << name << " | " << get("max_abs_time_error") << " | " << get("median_abs_time_error") << " | "
            << (l.contains("worst_time_case") ? l["worst_time_case"].get<std::string>() : "-") << " | "
            << get("max_abs_rate_error") << " | " << get("median_abs_rate_error") << " | "
            << l["worst_rate_case"].get<std::string>() << " |\n";
        }
    }

    // max / median of |time error| over the cases, one column per level, one row per law.
    void per_level_table(std::ostringstream &s, const std::vector<ReportedLaw> &laws, const nlohmann::json &m,
                         const std::vector<double> &fractions)
    {
      s << "\n|time error| per level, max / median over the cases that reach it:\n\n| law |";
      for (double f : fractions) s << " " << f << " R |";
      s << "\n| --- |";
      for (std::size_t l = 0; l < fractions.size(); ++l) s << " --- |";
      s << "\n";
      for (const ReportedLaw &law : laws)
        {
          s << "| " << law.key << " |";
          for (const auto &level : m[law.key]["per_level"])
            s << " "
              << (level["max_abs_time_error"].is_null() ? std::string("-")
                                                        : abs_pct(level["max_abs_time_error"].get<double>()) + " / " +
                                                            abs_pct(level["median_abs_time_error"].get<double>()))
              << " |";
          s << "\n";
        }
    }

    void case_tables(std::ostringstream &s, const std::vector<ReportedLaw> &laws, const std::vector<CaseReport> &cases,
                     const std::vector<double> &fractions)
    {
      s << "Time to reach each level of total centre convergence: t_FEM, and the error of the one-contact model "
           "(rate law + Digby + the flat geometry) with each law.\n\n| case |";
      for (double f : fractions)
        {
          s << " t_FEM at " << f << " R [s] |";
          for (const ReportedLaw &law : laws) s << " " << law.key << " at " << f << " R |";
        }
      s << "\n| --- |";
      for (std::size_t l = 0; l < (laws.size() + 1) * fractions.size(); ++l) s << " --- |";
      s << "\n";
      for (const CaseReport &c : cases)
        {
          s << "| " << c.c.id() << " |";
          for (std::size_t l = 0; l < fractions.size(); ++l)
            {
              if (c.fem_time_to_convergence[l] < 0.) s << " - |";
              else s << " " << std::setprecision(4) << c.fem_time_to_convergence[l] << " |";
              for (const LawComparison &law : c.laws) s << " " << pct(law.time_error[l]) << " |";
            }
          s << "\n";
        }
      s << "\nRate error (diagnostic): each rate law evaluated at the FEM's own stressed radius a and force N; max / "
           "median over the case's steps, and where the calibrated law's worst is.\n\n| case |";
      for (const ReportedLaw &law : laws) s << " " << law.key << " |";
      const std::size_t worst = laws.size() > 1 ? 1 : 0;  // the calibrated law
      s << " worst (" << laws[worst].key << ") at Delta u / R |\n| --- |";
      for (std::size_t l = 0; l <= laws.size(); ++l) s << " --- |";
      s << "\n";
      for (const CaseReport &c : cases)
        {
          s << "| " << c.c.id() << " |";
          for (const LawComparison &law : c.laws)
            s << " " << abs_pct(law.max_abs_rate_error) << " / " << abs_pct(law.median_abs_rate_error) << " |";
          s << " " << std::setprecision(3) << c.laws[worst].worst_delta_u / c.c.conditions.grain_radius << " |\n";
        }
    }
  }  // namespace

  ReportedLaw reported_law(const std::string &key, const RateLaw &law, const FlatGeometry &geometry)
  {
    // aliasing shared_ptrs that own nothing
    return {key, std::shared_ptr<const RateLaw>(std::shared_ptr<const RateLaw>(), &law),
            std::shared_ptr<const FlatGeometry>(std::shared_ptr<const FlatGeometry>(), &geometry)};
  }

  ErrorReport make_error_report(const std::vector<CalibrationCase> &cases, const std::vector<ContactRunSeries> &series,
                                const std::vector<CalibrationCase> &validation_cases,
                                const std::vector<ContactRunSeries> &validation_series, const Material &material,
                                const std::vector<ReportedLaw> &laws, const std::vector<double> &fractions)
  {
    for (std::size_t k = 0; k < laws.size(); ++k)
      for (std::size_t i = 0; i < k; ++i)
        if (laws[i].key == laws[k].key) throw InputError("error report: the law '" + laws[k].key + "' is listed twice");
    if (laws.empty()) throw InputError("error report: no law to compare");
    ErrorReport r;
    r.convergence_fractions = fractions;
    r.laws = laws;
    r.cases = case_reports(cases, series, material, laws, fractions);
    r.validation = case_reports(validation_cases, validation_series, material, laws, fractions);
    return r;
  }

  void write_error_report_h5(const ErrorReport &r, HDF5File &h5)
  {
    h5.write("/convergence_fractions", r.convergence_fractions, "1");
    write_cases_h5(r.laws, r.cases, "/cases", h5);
    write_cases_h5(r.laws, r.validation, "/validation_cases", h5);
  }

  nlohmann::json error_report_summary(const ErrorReport &r)
  {
    nlohmann::json j;
    j["convergence_fractions_of_R"] = r.convergence_fractions;
    j["laws"] = nlohmann::json::array();
    for (const ReportedLaw &l : r.laws)
      {
        nlohmann::json about = {
          {"key", l.key}, {"rate_law", l.law->description()}, {"flat_geometry", l.geometry->description()}};
        about.update(l.about);
        j["laws"].push_back(about);
      }
    j["matrix"] = laws_summary(r, r.cases);
    if (!r.validation.empty()) j["validation"] = laws_summary(r, r.validation);
    j["cases"] = cases_json(r.laws, r.cases);
    j["validation_cases"] = cases_json(r.laws, r.validation);
    j["units"] = {{"time", "s"},
                  {"convergence", "m"},
                  {"delta_u", "m"},
                  {"contact_radius", "m"},
                  {"errors", "relative (eq7/FEM - 1)"}};
    return j;
  }

  std::string error_report_markdown(const ErrorReport &r, const nlohmann::json &summary)
  {
    std::ostringstream s;
    s << "# Eq. 7 error report\n\n"
      << "How far the aggregate's one-contact model (rate law + Digby + the flat geometry) is from the finite-element "
         "contact, for each law on the same cases. Errors are relative: model / FEM - 1 (a positive time error: the "
         "model is late). How to read this report: docs/calibration.md.\n\n";
    for (const ReportedLaw &l : r.laws)
      s << "- " << l.key << ": " << l.law->description() << "; flat geometry: " << l.geometry->description() << "\n";
    s << "\n## Summary over the fitted matrix (" << r.cases.size() << " cases)\n\n";
    summary_table(s, r.laws, summary["matrix"]);
    per_level_table(s, r.laws, summary["matrix"], r.convergence_fractions);
    if (!r.validation.empty())
      {
        s << "\n## Summary over the held-out validation cases (" << r.validation.size() << " cases, never fitted)\n\n";
        summary_table(s, r.laws, summary["validation"]);
        per_level_table(s, r.laws, summary["validation"], r.convergence_fractions);
      }
    s << "\n## Fitted cases\n\n";
    case_tables(s, r.laws, r.cases, r.convergence_fractions);
    if (!r.validation.empty())
      {
        s << "\n## Held-out validation cases\n\n";
        case_tables(s, r.laws, r.validation, r.convergence_fractions);
      }
    s << "\n## Figures\n\n"
      << "![time error vs convergence](time_error_vs_convergence.png)\n\n"
      << "![rate error vs a](rate_error_vs_a.png)\n\n![rate error vs Delta u](rate_error_vs_delta_u.png)\n";
    return s.str();
  }
}  // namespace pscreep::calibration
