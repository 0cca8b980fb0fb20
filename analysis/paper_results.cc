#include "paper_results.h"

#include "../common/input_error.h"
#include "../common/text.h"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace pscreep::analysis
{
  namespace
  {

    const char *geometries[] = {"3d", "1d_isostatic", "1d_oedometric"};
    const double retardations[] = {1., 1e-3};

    // Table 2, columns 3-D, 1-D isostatic, 1-D oedometric, each at f_r = 1 and 0.001; NaN: no
    // uncertainty published.
    struct PaperRow
    {
      const char *quantity;  // the table2_paper key
      double value[6], uncertainty[6];
    };
    const PaperRow paper_table2[] = {
      {"xi_late", {0.43, 0.34, 0.50, 0.41, 0.56, 0.41}, {0.05, 0.03, 0.03, 0.04, 0.01, 0.01}},
      {"H0_kJ_per_mol", {43, 42, 43, 42, 43, 42}, {NAN, NAN, NAN, NAN, NAN, NAN}},
      {"n0", {0.28, 0.28, 0.33, 0.32, 0.34, 0.34}, {NAN, NAN, NAN, NAN, NAN, NAN}},
      {"H_inf_kJ_per_mol", {19, 11, 22, 13, 24, 13}, {NAN, NAN, NAN, NAN, NAN, NAN}},
      {"n_inf", {0.39, 0.29, 0.48, 0.38, 0.50, 0.38}, {NAN, NAN, NAN, NAN, NAN, NAN}}};
    const char *uncertainty_key(const std::string &q)
    {
      return q == "xi_late"            ? "xi_late_uncertainty"
             : q == "H0_kJ_per_mol"    ? "H0_uncertainty_kJ_per_mol"
             : q == "n0"               ? "n0_uncertainty"
             : q == "H_inf_kJ_per_mol" ? "H_inf_uncertainty_kJ_per_mol"
                                       : "n_inf_uncertainty";
    }

    // Times to 14 % strain in the paper's years (873 K, 80 MPa, R = 40 um).
    const double paper_t14[3][2] = {{4640, 30200}, {4070, 25400}, {3330, 20200}};

    // Table 1 at p_c = 0, 40, 80, 120 MPa: value and published standard deviation (NaN: none).
    struct Table1Row
    {
      const char *quantity, *unit;
      double value[4], std[4];
    };
    const Table1Row paper_table1[] = {{"porosity", "1", {0.434, 0.409, 0.395, 0.383}, {NAN, NAN, NAN, NAN}},
                                      {"contacts", "1", {716, 838, 880, 904}, {NAN, NAN, NAN, NAN}},
                                      {"coordination", "1", {5.2, 6.2, 6.6, 6.8}, {0.3, 0.2, 0.2, 0.2}},
                                      {"a_grain_grain", "um", {1.3, 2.3, 2.5, 2.7}, {0.3, 0.3, 0.4, 0.4}},
                                      {"a_grain_wall", "um", {2.3, 7.6, 9.4, 10.6}, {0.8, 2.2, 2.6, 3.0}},
                                      {"N_mean", "N", {0, 0.23, 0.44, 0.63}, {NAN, NAN, NAN, NAN}},
                                      {"N_std", "N", {0, 0.18, 0.34, 0.48}, {NAN, NAN, NAN, NAN}}};
    const double table1_pressures[] = {0., 40e6, 80e6, 120e6};

    /// One compared entry: the difference, and whether it lies within the combined uncertainty.
    nlohmann::json entry(double paper, double paper_uncertainty, double ours, double our_uncertainty)
    {
      nlohmann::json j = {{"paper", number_or_null(paper)},
                          {"paper_uncertainty", number_or_null(paper_uncertainty)},
                          {"ours", number_or_null(ours)},
                          {"our_uncertainty", number_or_null(our_uncertainty)},
                          {"difference", number_or_null(ours - paper)}};
      const double u = std::hypot(std::isfinite(paper_uncertainty) ? paper_uncertainty : 0.,
                                  std::isfinite(our_uncertainty) ? our_uncertainty : 0.);
      j["within_uncertainty"] =
        std::isfinite(ours) && u > 0. ? nlohmann::json(std::abs(ours - paper) <= u) : nlohmann::json(nullptr);
      return j;
    }

    double json_number(const nlohmann::json &j, const std::string &key)
    {
      return j.contains(key) && j[key].is_number() ? j[key].get<double>() : NAN;
    }

    nlohmann::json table2_comparison(const StudyAnalysis &a)
    {
      nlohmann::json rows = nlohmann::json::array();
      for (const PaperRow &row : paper_table2)
        for (int g = 0; g < 3; ++g)
          for (int f = 0; f < 2; ++f)
            {
              double ours = NAN, ours_u = NAN;
              for (const auto &t : a.table2_paper())
                if (t.geometry == geometries[g] && std::abs(t.film_retardation / retardations[f] - 1.) < 1e-6)
                  {
                    const nlohmann::json j = t.to_json();
                    ours = json_number(j, row.quantity);
                    ours_u = json_number(j, uncertainty_key(row.quantity));
                  }
              nlohmann::json e = entry(row.value[2 * g + f], row.uncertainty[2 * g + f], ours, ours_u);
              e["quantity"] = row.quantity;
              e["geometry"] = geometries[g];
              e["film_retardation"] = retardations[f];
              rows.push_back(e);
            }
      return rows;
    }

    bool same(double a, double b) { return std::abs(a / b - 1.) < 1e-6; }

    /// The run at 873 K, 80 MPa and the mean radius nearest 40 um (a 3-D pack's mean radius is
    /// that of its random radii: 40 um within 10 %) of a geometry and f_r, or null.
    const AnalysedRun *reference_run(const StudyAnalysis &a, const std::string &geometry, double fr)
    {
      const AnalysedRun *best = nullptr;
      for (const auto &r : a.runs())
        {
          const auto &c = r.run.conditions;
          if (c.geometry == geometry && same(c.film_retardation, fr) && same(c.temperature, 873.) &&
              same(c.pressure, 80e6) && std::abs(c.mean_radius / 40e-6 - 1.) < 0.1 &&
              (!best || std::abs(c.mean_radius - 40e-6) < std::abs(best->run.conditions.mean_radius - 40e-6)))
            best = &r;
        }
      return best;
    }

    /// The smoothed time to 14 % strain of that run, or NaN with the reason in `note`.
    double time_to_14_percent(const StudyAnalysis &a, const std::string &geometry, double fr, std::string &note)
    {
      const AnalysedRun *best = reference_run(a, geometry, fr);
      if (!best)
        {
          note = "no run at 873 K, 80 MPa, R = 40 um";
          return NAN;
        }
      const double t = best->curve.time_at_strain(0.14);
      if (t > 0.) return t;
      note = "run " + best->run.name + " ends at strain " + format_number(best->run.strain.back()) + ", before 14 %";
      return NAN;
    }

    /// The runs the ratios compare, for the figures: [{geometry, film_retardation, run}].
    nlohmann::json reference_runs(const StudyAnalysis &a)
    {
      nlohmann::json list = nlohmann::json::array();
      for (const char *g : geometries)
        for (double fr : retardations)
          if (const AnalysedRun *r = reference_run(a, g, fr))
            list.push_back({{"geometry", g}, {"film_retardation", fr}, {"run", r->run.name}});
      return list;
    }

    nlohmann::json time_ratio_comparison(const StudyAnalysis &a)
    {
      double ours[3][2];
      std::string notes[3][2];
      for (int g = 0; g < 3; ++g)
        for (int f = 0; f < 2; ++f) ours[g][f] = time_to_14_percent(a, geometries[g], retardations[f], notes[g][f]);
      nlohmann::json rows = nlohmann::json::array();
      const auto add = [&](const std::string &ratio, int g1, int f1, int g2, int f2) {
        nlohmann::json e = entry(paper_t14[g1][f1] / paper_t14[g2][f2], NAN, ours[g1][f1] / ours[g2][f2], NAN);
        e["ratio"] = ratio;
        std::string why = notes[g1][f1].empty() ? notes[g2][f2] : notes[g1][f1];
        if (!why.empty()) e["note"] = why;
        rows.push_back(e);
      };
      for (int f = 0; f < 2; ++f)
        {
          const std::string fr = f == 0 ? " (f_r = 1)" : " (f_r = 0.001)";
          add("3d / 1d_isostatic" + fr, 0, f, 1, f);
          add("3d / 1d_oedometric" + fr, 0, f, 2, f);
        }
      for (int g = 0; g < 3; ++g) add(std::string(geometries[g]) + ": f_r = 0.001 / f_r = 1", g, 1, g, 0);
      return rows;
    }

    /// Our value and standard deviation of a Table 1 quantity in one dry-compaction record.
    void table1_value(const nlohmann::json &rec, const std::string &q, double &value, double &std)
    {
      std = NAN;
      const auto mean_std = [&](const char *key, double scale) {
        if (!rec.contains(key)) return;
        value = json_number(rec[key], "mean") * scale;
        std = json_number(rec[key], "std") * scale;
      };
      if (q == "a_grain_grain") mean_std("a_grain_grain", 1e6);
      else if (q == "a_grain_wall") mean_std("a_grain_wall", 1e6);
      else if (q == "N_mean" || q == "N_std")
        {
          mean_std("N", 1.);
          if (q == "N_std") value = std, std = NAN;
        }
      else value = json_number(rec, q);
    }

    nlohmann::json table1_comparison(const std::vector<std::string> &preparations, std::string &source)
    {
      nlohmann::json records;
      for (const auto &d : preparations) try
          {
            const auto s = nlohmann::json::parse(read_text_file((std::filesystem::path(d) / "summary.json").string()));
            if (s.contains("dry_compaction") && s["dry_compaction"].is_array())
              {
                records = s["dry_compaction"];
                source = d;
                break;
              }
          }
        catch (const std::exception &)
          {
            // not readable: the next preparation, or no Table 1
          }
      nlohmann::json rows = nlohmann::json::array();
      if (records.is_null()) return rows;
      for (const Table1Row &row : paper_table1)
        for (int k = 0; k < 4; ++k)
          for (const auto &rec : records)
            if (std::abs(json_number(rec, "target_pressure") - table1_pressures[k]) < 1.)
              {
                double ours = NAN, ours_std = NAN;
                table1_value(rec, row.quantity, ours, ours_std);
                nlohmann::json e = entry(row.value[k], NAN, ours, NAN);
                e["quantity"] = row.quantity;
                e["unit"] = row.unit;
                e["pressure_Pa"] = table1_pressures[k];
                e["paper_std"] = number_or_null(row.std[k]);
                e["our_std"] = number_or_null(ours_std);
                rows.push_back(e);
              }
      return rows;
    }
  }  // namespace

  nlohmann::json paper_comparison(const StudyAnalysis &a, const std::vector<std::string> &preparations)
  {
    std::string table1_source;
    nlohmann::json table1 = table1_comparison(preparations, table1_source);
    nlohmann::json j = {
      {"source", "Bernabe, Evans et al., Pressure solution creep of random packs of spheres, J. Geophys. Res. "
                 "(docs/physics.md); Table 1, times to 14 % strain (as ratios), Table 2"},
      {"table2", table2_comparison(a)},
      {"time_to_14_percent_ratios", time_ratio_comparison(a)},
      {"reference_runs", reference_runs(a)},
      {"table1", table1},
      {"notes",
       {"table2 compares with table2_paper (the paper's convention: late values from the prefactor of the late "
        "power law, early ones at the early strain); within_uncertainty: |ours - paper| <= the combined "
        "uncertainty where either is known",
        "table1: paper_std and our_std are the standard deviations over the contacts, not uncertainties; at "
        "p_c = 0 our contacts count only force-carrying ones"}}};
    if (!table1_source.empty()) j["table1_source"] = table1_source;
    return j;
  }

  std::string paper_comparison_markdown(const nlohmann::json &c)
  {
    const auto num = [](const nlohmann::json &x, int digits) {
      if (!x.is_number()) return std::string("n/a");
      std::ostringstream s;
      s << std::setprecision(digits) << x.get<double>();
      return s.str();
    };
    const auto pm = [&](const nlohmann::json &e, const char *v, const char *u, int digits) {
      return num(e[v], digits) + (e[u].is_number() ? " +- " + num(e[u], 2) : "");
    };
    std::ostringstream out;
    out << "Against the paper's Table 2 (table2_paper):\n\n| quantity | geometry | f_r | paper | ours | difference |\n"
           "|---|---|---|---|---|---|\n";
    for (const auto &e : c["table2"])
      out << "| " << e["quantity"].get<std::string>() << " | " << e["geometry"].get<std::string>() << " | "
          << num(e["film_retardation"], 3) << " | " << pm(e, "paper", "paper_uncertainty", 3) << " | "
          << pm(e, "ours", "our_uncertainty", 3) << " | " << num(e["difference"], 2) << " |\n";
    out << "\nTimes to 14 % strain at 873 K, 80 MPa, R = 40 um, as ratios:\n\n| ratio | paper | ours | note |\n"
           "|---|---|---|---|\n";
    for (const auto &e : c["time_to_14_percent_ratios"])
      out << "| " << e["ratio"].get<std::string>() << " | " << num(e["paper"], 3) << " | " << num(e["ours"], 3) << " | "
          << e.value("note", std::string()) << " |\n";
    if (!c["table1"].empty())
      {
        out << "\nAgainst the paper's Table 1 (dry compaction; +- standard deviation over the contacts):\n\n"
               "| quantity | p_c (MPa) | paper | ours | difference |\n|---|---|---|---|---|\n";
        for (const auto &e : c["table1"])
          out << "| " << e["quantity"].get<std::string>() << " (" << e["unit"].get<std::string>() << ") | "
              << num(e["pressure_Pa"].get<double>() / 1e6, 4) << " | " << pm(e, "paper", "paper_std", 3) << " | "
              << pm(e, "ours", "our_std", 4) << " | " << num(e["difference"], 2) << " |\n";
      }
    return out.str();
  }
}  // namespace pscreep::analysis
