#include "analysis_tables.h"

#include "paper_results.h"

#include "../common/run_directory.h"

#include <filesystem>
#include <iomanip>
#include <sstream>

namespace fs = std::filesystem;

namespace pscreep::analysis
{
  namespace
  {
    std::string num(double x, int precision = 6)
    {
      if (!std::isfinite(x)) return "";
      std::ostringstream s;
      s << std::setprecision(precision) << x;
      return s.str();
    }

    std::string with_uncertainty(double x, double u, int precision)
    {
      if (!std::isfinite(x)) return "n/a";
      return num(x, precision) + (std::isfinite(u) ? " ± " + num(u, 2) : "");
    }

    void fit_columns(std::ostream &out, const ExponentFit &f)
    {
      out << ',' << (f.available ? num(f.value) : "") << ',' << (f.available ? num(f.uncertainty) : "");
    }

    std::string runs_csv(const StudyAnalysis &a)
    {
      std::ostringstream out;
      out << "run,geometry,temperature [K],pressure [Pa],film_retardation [1],mean_radius [m],final_time [s],"
             "final_strain [1]";
      for (const char *w : {"early", "late"})
        for (const char *q : {"xi", "a", "b"})
          out << ',' << q << '_' << w << " [1]," << q << '_' << w << "_uncertainty [1]";
      out << ",a_late_minus_1_minus_xi [1],b_late_minus_1_minus_xi_over_xi [1]\n";
      for (std::size_t i = 0; i < a.runs().size(); ++i)
        {
          const auto &c = a.runs()[i].run.conditions;
          out << a.runs()[i].run.name << ',' << c.geometry << ',' << num(c.temperature) << ',' << num(c.pressure) << ','
              << num(c.film_retardation) << ',' << num(c.mean_radius) << ',' << num(a.runs()[i].run.time.back()) << ','
              << num(a.runs()[i].run.strain.back());
          for (const WindowExponents *w : {&a.exponents()[i].early, &a.exponents()[i].late})
            for (const ExponentFit *f : {&w->xi, &w->a, &w->b}) fit_columns(out, *f);
          const auto &late = a.exponents()[i].late;
          out << ',' << (late.a.available ? num(late.a_check) : "") << ','
              << (late.a.available ? num(late.b_check) : "") << '\n';
        }
      return out.str();
    }

    std::string apparent_csv(const StudyAnalysis &a)
    {
      std::ostringstream out;
      out << "quantity,unit,geometry,film_retardation [1],fixed,strain [1],value,uncertainty,r_squared [1],runs\n";
      for (const auto &f : a.families())
        {
          std::string fixed;
          for (auto it = f.fixed.begin(); it != f.fixed.end(); ++it)
            fixed += (fixed.empty() ? "" : " ") + it.key() + "=" + num(it.value().get<double>());
          for (const auto &v : f.values)
            out << symbol(f.quantity) << ',' << (f.quantity == ApparentQuantity::activation_enthalpy ? "kJ/mol" : "1")
                << ',' << f.geometry << ',' << num(f.film_retardation) << ',' << fixed << ',' << num(v.strain) << ','
                << (v.available ? num(v.value) : "") << ','
                << (v.available && v.uncertainty >= 0. ? num(v.uncertainty) : "") << ','
                << (v.available ? num(v.r_squared) : "") << ',' << v.runs << '\n';
        }
      return out.str();
    }

    std::string classic_csv(const StudyAnalysis &a)
    {
      std::ostringstream out;
      out << "run,geometry,eq9_q [1],eq9_r_squared [1],eq9_rms_residual_ln_rate [1],"
             "inverse_rate_slope [1],inverse_rate_intercept [s],inverse_rate_r_squared [1],"
             "inverse_rate_rms_relative_residual [1]\n";
      for (std::size_t i = 0; i < a.runs().size(); ++i)
        {
          const ClassicFit &p = a.classic_law()[i].log_rate_vs_porosity, &t = a.classic_law()[i].inverse_rate_vs_time;
          out << a.runs()[i].run.name << ',' << a.runs()[i].run.conditions.geometry << ','
              << (p.available ? num(p.slope) + ',' + num(p.r_squared) + ',' + num(p.rms_residual) : ",,") << ','
              << (t.available
                    ? num(t.slope) + ',' + num(t.intercept) + ',' + num(t.r_squared) + ',' + num(t.rms_residual)
                    : ",,,")
              << '\n';
        }
      return out.str();
    }

    std::string curve_csv(const AnalysedRun &r)
    {
      const auto &m = r.run.microstructure;
      const bool micro = m.count("N_mean") && m.count("N_std") && m.count("coordination_without_rattlers") &&
                         m.count("grain_grain/a_mean");
      std::ostringstream out;
      out << "time [s],strain [1],strain_smoothed [1],porosity [1],strain_rate [1/s],local_exponent [1]";
      if (micro) out << ",z_c [1],N_over_N0 [1],sigma_N_over_N0 [1],a_over_r [1]";
      out << '\n';
      const double N0 = micro ? m.at("N_mean").front() : 0.;
      for (std::size_t i = 0; i < r.run.time.size(); ++i)
        {
          const double t = r.run.time[i];
          const bool smooth = t > 0. && r.run.strain[i] > 0.;
          out << num(t, 10) << ',' << num(r.run.strain[i], 10) << ',' << (smooth ? num(r.curve.strain(t), 10) : "")
              << ',' << (r.run.porosity.empty() ? "" : num(r.run.porosity[i], 10)) << ','
              << (smooth ? num(r.curve.strain_rate(t), 8) : "") << ',' << (smooth ? num(r.curve.log_slope(t)) : "");
          if (micro)
            out << ',' << num(m.at("coordination_without_rattlers")[i]) << ',' << num(m.at("N_mean")[i] / N0) << ','
                << num(m.at("N_std")[i] / N0) << ','
                << num(m.at("grain_grain/a_mean")[i] / r.run.conditions.mean_radius);
          out << '\n';
        }
      return out.str();
    }

    std::string file_name(std::string run)
    {
      for (char &c : run)
        if (c == '/' || c == '\\') c = '_';
      return run + ".csv";
    }
  }  // namespace

  namespace
  {
    void table2_rows(std::ostringstream &out, const std::vector<Table2Record> &table)
    {
      out << "| geometry | f_r | xi late | H_0 (kJ/mol) | H_inf (kJ/mol) | n_0 | n_inf | reference run |\n"
          << "|---|---|---|---|---|---|---|---|\n";
      for (const auto &t : table)
        out << "| " << t.geometry << " | " << num(t.film_retardation) << " | "
            << with_uncertainty(t.xi_late, t.xi_late_uncertainty, 3) << " | "
            << with_uncertainty(t.H0, t.H0_uncertainty, 4) << " | " << with_uncertainty(t.H_inf, t.H_inf_uncertainty, 4)
            << " | " << with_uncertainty(t.n0, t.n0_uncertainty, 3) << " | "
            << with_uncertainty(t.n_inf, t.n_inf_uncertainty, 3) << " | " << t.reference_run << " |\n";
    }

    /// "over the last 1 decade(s) of each run", or where the after-crossover window starts.
    std::string late_window_text(const ExponentWindowParameters &w)
    {
      if (w.late_window == ExponentWindowParameters::LateWindow::after_crossover)
        return "from " + num(w.crossover_factor) + " times the early-late crossover time to the end of each run";
      return "over the last " + num(w.late_decades) + " decade(s) of each run";
    }
  }  // namespace

  std::string table2_markdown(const StudyAnalysis &a)
  {
    std::ostringstream out;
    out << "Table 2, fixed-strain sensitivities (analysis.json `table2`): H and n from the strain rates at "
           "fixed strain; H_0, n_0 at the smallest strain level where available, H_inf, n_inf at the largest "
           "(keys *_strain); xi late "
        << late_window_text(a.settings().windows) << ".\n\n";
    table2_rows(out, a.table2());
    out << "\nTable 2 in the paper's convention (analysis.json `table2_paper`): H_0, n_0 at the fixed strain "
        << num(a.settings().paper_early_strain)
        << " (the early regime); H_inf, n_inf from the prefactor A of the late power law eps = A t^xi "
           "(one xi per family, "
        << late_window_text(a.settings().windows) << "), about xi times the fixed-strain values.\n\n";
    table2_rows(out, a.table2_paper());
    out << "\nn/a: not available (analysis.json `notes` says why).\n";
    return out.str();
  }

  void write_analysis_tables(const StudyAnalysis &a, const std::string &directory)
  {
    const fs::path d(directory);
    fs::create_directories(d / "curves");
    nlohmann::json j = a.to_json();
    j["paper_comparison"] = paper_comparison(a, a.preparation_directories());
    atomic_write_text((d / "analysis.json").string(), j.dump(2) + "\n");
    atomic_write_text((d / "table2.md").string(),
                      table2_markdown(a) + "\n" + paper_comparison_markdown(j["paper_comparison"]));
    atomic_write_text((d / "runs.csv").string(), runs_csv(a));
    atomic_write_text((d / "apparent_parameters.csv").string(), apparent_csv(a));
    atomic_write_text((d / "classic_law.csv").string(), classic_csv(a));
    for (const auto &r : a.runs()) atomic_write_text((d / "curves" / file_name(r.run.name)).string(), curve_csv(r));
  }
}  // namespace pscreep::analysis
