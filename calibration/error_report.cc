#include "error_report.h"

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

    LawComparison compare(const CalibrationCase &c, const ContactRunSeries &fem, const Material &material,
                          const Eq7RateLaw &law, const std::vector<double> &levels,
                          const std::vector<double> &fem_times)
    {
      LawComparison out;
      const ContactKinetics k = material.kinetics(c.conditions.temperature, c.conditions.film_retardation);
      double worst = -1.;
      for (std::size_t j = 0; j < fem.time.size(); ++j)
        {
          const double r = law.convergence_rate(k, fem.force, fem.contact_radius[j]);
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
      out.trajectory = integrate_eq7_trajectory(c.conditions, material, law, fem.delta_u.back(), 1e-7);
      for (std::size_t l = 0; l < levels.size(); ++l)
        {
          const double t = time_to_reach(out.trajectory.time, out.trajectory.delta_u, levels[l]);
          out.time_to_delta_u.push_back(t);
          out.time_error.push_back(t > 0. && fem_times[l] > 0. ? t / fem_times[l] - 1. : std::nan(""));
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
  }  // namespace

  ErrorReport make_error_report(const std::vector<CalibrationCase> &cases,
                                const std::vector<ContactRunSeries> &series, const Material &material,
                                const Eq7RateLaw &default_law, const Eq7RateLaw &calibrated_law,
                                const std::vector<double> &fractions)
  {
    ErrorReport r;
    r.delta_u_fractions = fractions;
    for (std::size_t i = 0; i < cases.size(); ++i)
      {
        CaseReport c;
        c.c = cases[i];
        c.fem = series[i];
        std::vector<double> levels;
        for (double f : fractions) levels.push_back(f * cases[i].conditions.grain_radius);
        for (double l : levels) c.fem_time_to_delta_u.push_back(time_to_reach(c.fem.time, c.fem.delta_u, l));
        c.default_law = compare(c.c, c.fem, material, default_law, levels, c.fem_time_to_delta_u);
        c.calibrated_law = compare(c.c, c.fem, material, calibrated_law, levels, c.fem_time_to_delta_u);
        r.cases.push_back(std::move(c));
      }
    return r;
  }

  void write_error_report_h5(const ErrorReport &r, HDF5File &h5)
  {
    h5.write("/delta_u_fractions", r.delta_u_fractions, "1");
    for (std::size_t i = 0; i < r.cases.size(); ++i)
      {
        const CaseReport &c = r.cases[i];
        const std::string g = "/cases/" + c.c.id();
        c.fem.write(h5, g + "/fem");
        h5.write(g + "/fem_time_to_delta_u", c.fem_time_to_delta_u, "s");
        for (const auto &[name, l] : {std::pair<std::string, const LawComparison *>{"eq7_default", &c.default_law},
                                      {"eq7_calibrated", &c.calibrated_law}})
          {
            h5.write(g + "/" + name + "/rate", l->rate, "m/s");
            h5.write(g + "/" + name + "/relative_rate_error", l->relative_error, "1");
            h5.write(g + "/" + name + "/trajectory/time", l->trajectory.time, "s");
            h5.write(g + "/" + name + "/trajectory/delta_u", l->trajectory.delta_u, "m");
            h5.write(g + "/" + name + "/trajectory/contact_radius", l->trajectory.contact_radius, "m");
            h5.write(g + "/" + name + "/time_to_delta_u", l->time_to_delta_u, "s");
          }
        h5.write_attribute(g, "grain_radius", std::to_string(c.c.conditions.grain_radius));
      }
  }

  nlohmann::json error_report_summary(const ErrorReport &r)
  {
    nlohmann::json j;
    j["delta_u_fractions_of_R"] = r.delta_u_fractions;
    j["matrix"] = {{"eq7_default", law_summary(r.cases, false)}, {"eq7_calibrated", law_summary(r.cases, true)}};
    nlohmann::json cases = nlohmann::json::array();
    for (const CaseReport &c : r.cases)
      {
        nlohmann::json cj = {{"id", c.c.id()},
                             {"family", family_name(c.c.conditions.family)},
                             {"grain_radius", c.c.conditions.grain_radius},
                             {"force", c.c.conditions.force},
                             {"initial_flat_radius", c.c.conditions.initial_flat_radius},
                             {"temperature", c.c.conditions.temperature},
                             {"film_retardation", c.c.conditions.film_retardation},
                             {"fem_final_delta_u", c.fem.delta_u.back()},
                             {"fem_final_time", c.fem.time.back()},
                             {"fem_time_to_delta_u", finite_or_null(c.fem_time_to_delta_u)}};
        for (const auto &[name, l] : {std::pair<std::string, const LawComparison *>{"eq7_default", &c.default_law},
                                      {"eq7_calibrated", &c.calibrated_law}})
          cj[name] = {{"max_abs_rate_error", l->max_abs_rate_error},
                      {"median_abs_rate_error", l->median_abs_rate_error},
                      {"worst_at_delta_u", l->worst_delta_u},
                      {"worst_at_contact_radius", l->worst_contact_radius},
                      {"time_to_delta_u", finite_or_null(l->time_to_delta_u)},
                      {"time_error", errors_or_null(l->time_error)}};
        cases.push_back(cj);
      }
    j["cases"] = cases;
    j["units"] = {{"time", "s"}, {"delta_u", "m"}, {"contact_radius", "m"}, {"errors", "relative (eq7/FEM - 1)"}};
    return j;
  }

  std::string error_report_markdown(const ErrorReport &r, const nlohmann::json &summary,
                                    const std::string &default_law, const std::string &calibrated_law)
  {
    std::ostringstream s;
    auto pct = [](double x) {  // signed relative error
      std::ostringstream o;
      if (!std::isfinite(x)) return std::string("-");
      o << std::showpos << std::fixed << std::setprecision(1) << 100. * x << "%";
      return o.str();
    };
    auto abs_pct = [](double x) {  // magnitude of a relative error
      std::ostringstream o;
      o << std::fixed << std::setprecision(1) << 100. * x << "%";
      return o.str();
    };
    s << "# Eq. 7 error report\n\n"
      << "How far the approximate one-contact law (eq. 7) is from the finite-element contact.\n"
      << "Errors are relative: eq. 7 / FEM - 1 (positive: eq. 7 too fast). How to read this report: docs/calibration.md.\n\n"
      << "- default law: " << default_law << "\n- calibrated law: " << calibrated_law << "\n\n"
      << "## Summary over the matrix (" << r.cases.size() << " cases)\n\n"
      << "| law | max abs rate error | median abs rate error | worst case (rate) | max abs time error | worst case (time) |\n"
      << "| --- | --- | --- | --- | --- | --- |\n";
    for (const char *name : {"eq7_default", "eq7_calibrated"})
      {
        const auto &m = summary["matrix"][name];
        s << "| " << name << " | " << abs_pct(m["max_abs_rate_error"].get<double>()) << " | "
          << abs_pct(m["median_abs_rate_error"].get<double>()) << " | " << m["worst_rate_case"].get<std::string>() << " | "
          << (m.contains("max_abs_time_error") ? abs_pct(m["max_abs_time_error"].get<double>()) : "-") << " | "
          << (m.contains("worst_time_case") ? m["worst_time_case"].get<std::string>() : "-") << " |\n";
      }
    s << "\n## Rate error per case\n\nEq. 7 evaluated at the FEM's own stressed radius a and force N.\n\n"
      << "| case | default: max | default: median | calibrated: max | calibrated: median | worst (calibrated) at Delta u / R |\n"
      << "| --- | --- | --- | --- | --- | --- |\n";
    for (const CaseReport &c : r.cases)
      s << "| " << c.c.id() << " | " << abs_pct(c.default_law.max_abs_rate_error) << " | "
        << abs_pct(c.default_law.median_abs_rate_error) << " | " << abs_pct(c.calibrated_law.max_abs_rate_error) << " | "
        << abs_pct(c.calibrated_law.median_abs_rate_error) << " | " << std::setprecision(3)
        << c.calibrated_law.worst_delta_u / c.c.conditions.grain_radius << " |\n";
    s << "\n## Time to reach Delta u (trajectory error)\n\n"
      << "Eq. 7 + Digby + cap geometry integrated alone, against the FEM. Entries: t_FEM [s] / error of eq. 7 default / calibrated.\n\n| case |";
    for (double f : r.delta_u_fractions) s << " Delta u = " << f << " R |";
    s << "\n| --- |";
    for (std::size_t l = 0; l < r.delta_u_fractions.size(); ++l) s << " --- |";
    s << "\n";
    for (const CaseReport &c : r.cases)
      {
        s << "| " << c.c.id() << " |";
        for (std::size_t l = 0; l < r.delta_u_fractions.size(); ++l)
          {
            if (c.fem_time_to_delta_u[l] < 0.) s << " not reached |";
            else
              s << " " << std::setprecision(3) << std::scientific << c.fem_time_to_delta_u[l] << std::defaultfloat
                << " / " << pct(c.default_law.time_error[l]) << " / " << pct(c.calibrated_law.time_error[l]) << " |";
          }
        s << "\n";
      }
    s << "\n## Figures\n\n"
      << "![rate error vs Delta u](rate_error_vs_delta_u.png)\n\n![rate error vs a](rate_error_vs_a.png)\n\n"
      << "![Delta u(t)](trajectories.png)\n";
    return s.str();
  }
}  // namespace pscreep
