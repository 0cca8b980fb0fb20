#include "study_analysis.h"

#include "late_prefactor.h"

#include "../common/input_error.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>

namespace fs = std::filesystem;

namespace pscreep::analysis
{
  namespace
  {

    /// The family of quantity q for (geometry, f_r) with the most runs, or nullptr.
    const ApparentFamily *main_family(const std::vector<ApparentFamily> &families, ApparentQuantity q,
                                      const std::string &geometry, double fr)
    {
      const ApparentFamily *best = nullptr;
      for (const auto &f : families)
        if (f.quantity == q && f.geometry == geometry && f.film_retardation == fr &&
            (!best || f.members.size() > best->members.size()))
          best = &f;
      return best;
    }

    /// (value, uncertainty, strain) at the first or last available strain level.
    void end_value(const ApparentFamily *f, bool last, double &value, double &uncertainty, double &strain)
    {
      if (!f) return;
      const ApparentValue *chosen = nullptr;
      for (const auto &v : f->values)
        if (v.available && (!chosen || last)) chosen = &v;
      if (!chosen) return;
      value = chosen->value;
      uncertainty = chosen->uncertainty >= 0. ? chosen->uncertainty : NAN;
      strain = chosen->strain;
    }

    int geometry_order(const std::string &g)
    {
      return g == "3d" ? 0 : g == "1d_isostatic" ? 1 : g == "1d_oedometric" ? 2 : g == "3d_oedometric" ? 3 : 4;
    }
  }  // namespace

  nlohmann::json number_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

  nlohmann::json Table2Record::to_json() const
  {
    nlohmann::json j = {{"geometry", geometry},
                        {"film_retardation", film_retardation},
                        {"reference_run", reference_run},
                        {"xi_late", number_or_null(xi_late)},
                        {"xi_late_uncertainty", number_or_null(xi_late_uncertainty)},
                        {"H0_kJ_per_mol", number_or_null(H0)},
                        {"H0_uncertainty_kJ_per_mol", number_or_null(H0_uncertainty)},
                        {"H0_strain", number_or_null(H0_strain)},
                        {"H_inf_kJ_per_mol", number_or_null(H_inf)},
                        {"H_inf_uncertainty_kJ_per_mol", number_or_null(H_inf_uncertainty)},
                        {"H_inf_strain", number_or_null(H_inf_strain)},
                        {"n0", number_or_null(n0)},
                        {"n0_uncertainty", number_or_null(n0_uncertainty)},
                        {"n0_strain", number_or_null(n0_strain)},
                        {"n_inf", number_or_null(n_inf)},
                        {"n_inf_uncertainty", number_or_null(n_inf_uncertainty)},
                        {"n_inf_strain", number_or_null(n_inf_strain)},
                        {"notes", notes}};
    if (!details.is_null()) j["late_prefactor_fits"] = details;
    return j;
  }

  StudyAnalysis::StudyAnalysis(const std::string &study_directory, const std::string &excluded,
                               const StudyAnalysisParameters &settings)
      : settings_(settings), study_directory_(study_directory)
  {
    if (!fs::is_directory(study_directory)) throw InputError("'" + study_directory + "' is not a directory");
    read_runs(study_directory, excluded);
    for (const auto &r : runs_)
      {
        exponents_.push_back(fit_creep_exponents(r.curve, settings_.windows));
        classic_.push_back(test_classic_law(r.curve, settings_.classic_law));
      }
    families_ = apparent_parameters(runs_, settings_.strain_levels);
    assemble_table2();
  }

  bool StudyAnalysis::is_preparation(const std::string &run) const
  {
    return std::find(preparations_.begin(), preparations_.end(), run) != preparations_.end();
  }

  std::vector<std::string> StudyAnalysis::preparation_directories() const
  {
    std::vector<std::string> directories;
    for (const auto &p : preparations_) directories.push_back((fs::path(study_directory_) / p).string());
    return directories;
  }

  void StudyAnalysis::read_runs(const std::string &study_directory, const std::string &excluded)
  {
    const auto directories = find_run_directories(study_directory, excluded);
    for (const auto &d : directories)
      {
        const std::string name = fs::relative(d, study_directory).string();
        if (!settings_.only_runs.empty() &&
            std::find(settings_.only_runs.begin(), settings_.only_runs.end(), name) == settings_.only_runs.end())
          continue;
        try
          {
            CreepRun run = read_creep_run(d, name);
            SmoothCreepCurve curve(run.time, run.strain, run.porosity, settings_.smoothing);
            runs_.push_back({std::move(run), std::move(curve)});
          }
        catch (const NotACreepRun &e)
          {
            skipped_.emplace_back(name, e.what());
            preparations_.push_back(name);
          }
        catch (const DamagedRun &e)
          {
            if (!settings_.skip_damaged)
              throw InputError(std::string(e.what()) +
                               ": run it again ('pscreep study' reruns damaged runs), or analyse without it "
                               "with --skip-damaged");
            skipped_.emplace_back(name, e.what());
            damaged_.emplace_back(name, e.what());
          }
        catch (const InputError &e)
          {
            skipped_.emplace_back(name, e.what());
          }
      }
    if (runs_.empty())
      {
        std::string why = directories.empty() ? "no run directory (with summary.json and results.h5)"
                                              : std::to_string(directories.size()) + " run directories, none readable";
        if (!skipped_.empty()) why += "; first: " + skipped_.front().second;
        throw InputError("no creep runs to analyse in '" + study_directory + "': " + why);
      }
  }

  std::vector<std::pair<std::string, double>> StudyAnalysis::table2_groups() const
  {
    std::vector<std::pair<std::string, double>> groups;
    for (const auto &r : runs_)
      {
        const std::pair<std::string, double> g(r.run.conditions.geometry, r.run.conditions.film_retardation);
        if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
      }
    std::sort(groups.begin(), groups.end(), [](const auto &a, const auto &b) {
      return geometry_order(a.first) != geometry_order(b.first) ? geometry_order(a.first) < geometry_order(b.first)
                                                                : a.second > b.second;
    });
    return groups;
  }

  void StudyAnalysis::set_reference_run(Table2Record &rec, const ApparentFamily *nf, const ApparentFamily *hf) const
  {
    // In both the n and the H family if possible (873 K, 80 MPa in the paper's matrix), else
    // in the most of the n, H and m families (80 MPa, 40 um in a matrix of one temperature),
    // else the first run of the group.
    const ApparentFamily *mf =
      main_family(families_, ApparentQuantity::grain_size_exponent, rec.geometry, rec.film_retardation);
    const auto in = [](const ApparentFamily *f, std::size_t i) {
      return f && std::count(f->members.begin(), f->members.end(), i) > 0;
    };
    std::size_t ref = runs_.size();
    int best = -1;
    for (std::size_t i = 0; i < runs_.size(); ++i)
      {
        const auto &c = runs_[i].run.conditions;
        if (c.geometry != rec.geometry || c.film_retardation != rec.film_retardation) continue;
        const int score = 4 * (in(nf, i) && in(hf, i)) + in(nf, i) + in(hf, i) + in(mf, i);
        if (score > best) ref = i, best = score;
      }
    rec.reference_run = runs_[ref].run.name;
    const ExponentFit &xi = exponents_[ref].late.xi;
    if (xi.available) rec.xi_late = xi.value, rec.xi_late_uncertainty = xi.uncertainty;
    else rec.notes.push_back("xi_late not available: " + xi.note);
  }

  void StudyAnalysis::assemble_table2()
  {
    const std::vector<ApparentFamily> early_families = apparent_parameters(runs_, {settings_.paper_early_strain});
    for (const auto &[geometry, fr] : table2_groups())
      {
        Table2Record rec;
        rec.geometry = geometry;
        rec.film_retardation = fr;
        const ApparentFamily *nf = main_family(families_, ApparentQuantity::stress_exponent, geometry, fr);
        const ApparentFamily *hf = main_family(families_, ApparentQuantity::activation_enthalpy, geometry, fr);
        end_value(nf, false, rec.n0, rec.n0_uncertainty, rec.n0_strain);
        end_value(nf, true, rec.n_inf, rec.n_inf_uncertainty, rec.n_inf_strain);
        end_value(hf, false, rec.H0, rec.H0_uncertainty, rec.H0_strain);
        end_value(hf, true, rec.H_inf, rec.H_inf_uncertainty, rec.H_inf_strain);
        if (!nf) rec.notes.push_back("n not available: no two runs differ only in the pressure");
        else if (!std::isfinite(rec.n0))
          rec.notes.push_back("n not available: the pressure runs share no strain level");
        if (!hf) rec.notes.push_back("H not available: no two runs differ only in the temperature");
        else if (!std::isfinite(rec.H0))
          rec.notes.push_back("H not available: the temperature runs share no strain level");
        set_reference_run(rec, nf, hf);
        table2_.push_back(rec);
        table2_paper_.push_back(paper_record(geometry, fr, nf, hf, early_families));
      }
  }

  Table2Record StudyAnalysis::paper_record(const std::string &geometry, double fr, const ApparentFamily *nf,
                                           const ApparentFamily *hf,
                                           const std::vector<ApparentFamily> &early_families) const
  {
    Table2Record rec;
    rec.geometry = geometry;
    rec.film_retardation = fr;
    rec.details = nlohmann::json::object();
    // Early: the fixed-strain values at the early strain (the early families have the same members).
    end_value(main_family(early_families, ApparentQuantity::stress_exponent, geometry, fr), false, rec.n0,
              rec.n0_uncertainty, rec.n0_strain);
    end_value(main_family(early_families, ApparentQuantity::activation_enthalpy, geometry, fr), false, rec.H0,
              rec.H0_uncertainty, rec.H0_strain);
    if (!std::isfinite(rec.n0))
      rec.notes.push_back("n_0 not available at strain " + format_number(settings_.paper_early_strain));
    if (!std::isfinite(rec.H0))
      rec.notes.push_back("H_0 not available at strain " + format_number(settings_.paper_early_strain));
    // Late: the slopes of the late power law's prefactor.
    const auto late = [&](const ApparentFamily *f, double &value, double &uncertainty, const char *key) {
      if (!f) return;
      const LatePrefactorFit p = fit_late_prefactor(*f, runs_, exponents_, settings_.windows.points_per_decade);
      if (!p.available)
        {
          rec.notes.push_back(std::string(key) + " " + p.note);
          return;
        }
      value = p.value;
      uncertainty = p.uncertainty >= 0. ? p.uncertainty : NAN;
      rec.details[key] = {{"shared_late_xi", p.shared_xi},
                          {"r_squared", p.r_squared},
                          {"runs", p.ln_prefactor.size()},
                          {"nonparallel", p.nonparallel}};
    };
    late(nf, rec.n_inf, rec.n_inf_uncertainty, "n_inf");
    late(hf, rec.H_inf, rec.H_inf_uncertainty, "H_inf");
    if (!nf) rec.notes.push_back("n not available: no two runs differ only in the pressure");
    if (!hf) rec.notes.push_back("H not available: no two runs differ only in the temperature");
    set_reference_run(rec, nf, hf);
    return rec;
  }

  nlohmann::json StudyAnalysis::to_json() const
  {
    nlohmann::json runs = nlohmann::json::array();
    for (std::size_t i = 0; i < runs_.size(); ++i)
      {
        const auto &r = runs_[i];
        nlohmann::json at_strain = nlohmann::json::array();
        for (double e : settings_.strain_levels)
          {
            const double t = r.curve.time_at_strain(e);
            at_strain.push_back({{"strain", e},
                                 {"time_s", number_or_null(t > 0. ? t : NAN)},
                                 {"rate_per_s", number_or_null(t > 0. ? r.curve.strain_rate(t) : NAN)}});
          }
        runs.push_back({{"name", r.run.name},
                        {"conditions", conditions_json(r.run.conditions)},
                        {"at_strain_levels", at_strain},
                        {"final_time_s", r.run.time.back()},
                        {"final_strain", r.run.strain.back()},
                        {"exponents", exponents_[i].to_json()},
                        {"classic_law", classic_[i].to_json()}});
      }
    nlohmann::json families = nlohmann::json::array();
    for (const auto &f : families_) families.push_back(f.to_json(runs_));
    nlohmann::json table = nlohmann::json::array();
    for (const auto &t : table2_) table.push_back(t.to_json());
    nlohmann::json paper_table = nlohmann::json::array();
    for (const auto &t : table2_paper_) paper_table.push_back(t.to_json());
    nlohmann::json skipped = nlohmann::json::array();
    for (const auto &[d, why] : skipped_) skipped.push_back({{"run", d}, {"reason", why}});
    nlohmann::json damaged = nlohmann::json::array();
    for (const auto &[d, why] : damaged_) damaged.push_back({{"run", d}, {"reason", why}});
    return {{"runs", runs},
            {"apparent_parameters", families},
            {"table2", table},
            {"table2_paper", paper_table},
            {"skipped_runs", skipped},
            {"damaged_runs", damaged},
            {"strain_levels", settings_.strain_levels},
            {"settings",
             {{"smoothing_half_width_decades", settings_.smoothing.half_width_decades},
              {"smoothing_minimum_points", settings_.smoothing.minimum_points},
              {"early_window_strains", {settings_.windows.early_strain_begin, settings_.windows.early_strain_end}},
              {"late_window_decades", settings_.windows.late_decades},
              {"late_window", settings_.windows.late_window == ExponentWindowParameters::LateWindow::after_crossover
                                ? "after crossover"
                                : "last decades"},
              {"crossover_factor", settings_.windows.crossover_factor},
              {"classic_law_from_strain", settings_.classic_law.from_strain},
              {"paper_early_strain", settings_.paper_early_strain}}},
            {"units",
             {{"H", "kJ/mol"},
              {"time", "s"},
              {"pressure", "Pa"},
              {"temperature", "K"},
              {"radius", "m"},
              {"strain", "1"},
              {"rate", "1/s"}}}};
  }
}  // namespace pscreep::analysis
