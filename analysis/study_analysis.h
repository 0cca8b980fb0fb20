// The constitutive analysis of a study: every creep run found under the study directory is
// smoothed and differentiated (SmoothCreepCurve), its exponents xi, a, b are fitted in the
// early and late windows (CreepExponents) and the classic law is tested (ClassicLawTest);
// across runs, n, H and m are fitted at fixed strain levels (ApparentFamily), and the
// Table-2 summary (xi_late, H_0, n_0, H_inf, n_inf per geometry and f_r) is assembled.
//
// Two Table-2 summaries, per geometry and f_r, from the n and H families with the most runs:
// - `table2`, fixed-strain sensitivities: H_0 and n_0 are H and n at the smallest strain level
//   at which they are available (nominally 0.5 %), H_inf and n_inf at the largest (nominally
//   14 %);
// - `table2_paper`, the paper's convention: H_0 and n_0 are the fixed-strain values at the
//   early strain `paper_early_strain` (0.2 %: the early regime, where eps ~ t and the two
//   conventions agree); H_inf and n_inf are the sensitivities of the late power law's
//   prefactor (late_prefactor.h), about xi times the late fixed-strain values.
// In both, xi_late is the late-window xi of the run shared by the n and H families (the
// reference run), else of the first run.
#pragma once

#include "apparent_parameters.h"
#include "classic_law_test.h"
#include "creep_exponents.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace pscreep::analysis
{
  struct StudyAnalysisParameters
  {
    SmoothingParameters smoothing;
    ExponentWindowParameters windows;
    ClassicLawParameters classic_law;
    std::vector<double> strain_levels = {0.005, 0.01, 0.02, 0.05, 0.1, 0.14};
    double paper_early_strain = 2e-3;    // H_0, n_0 of table2_paper
    bool skip_damaged = false;           // --skip-damaged: a damaged run is skipped and listed, not an error
    std::vector<std::string> only_runs;  // names relative to the study (a study's own plan); empty: all
  };

  /// x as JSON, or null where it is not a finite number (not available).
  nlohmann::json number_or_null(double x);

  struct Table2Record
  {
    std::string geometry;
    double film_retardation = 0.;
    std::string reference_run;
    // NaN where not available (written as null)
    double xi_late = NAN, xi_late_uncertainty = NAN;
    double H0 = NAN, H0_uncertainty = NAN, H0_strain = NAN, H_inf = NAN, H_inf_uncertainty = NAN, H_inf_strain = NAN;
    double n0 = NAN, n0_uncertainty = NAN, n0_strain = NAN, n_inf = NAN, n_inf_uncertainty = NAN, n_inf_strain = NAN;
    std::vector<std::string> notes;
    nlohmann::json details;  // what the convention adds (table2_paper: the late fits), or null
    nlohmann::json to_json() const;
  };

  class StudyAnalysis
  {
  public:
    /// Reads every run under `study_directory` (except `excluded`, the output directory).
    /// A damaged run is an InputError (or, with skip_damaged, skipped and listed); runs that
    /// cannot be analysed are skipped and listed; no readable run at all is an InputError.
    StudyAnalysis(const std::string &study_directory, const std::string &excluded,
                  const StudyAnalysisParameters &settings);

    const StudyAnalysisParameters &settings() const { return settings_; }
    const std::vector<AnalysedRun> &runs() const { return runs_; }
    const std::vector<CreepExponents> &exponents() const { return exponents_; }
    const std::vector<ClassicLawTest> &classic_law() const { return classic_; }
    const std::vector<ApparentFamily> &families() const { return families_; }
    const std::vector<Table2Record> &table2() const { return table2_; }
    const std::vector<Table2Record> &table2_paper() const { return table2_paper_; }
    /// (run directory, reason) of every run that could not be analysed.
    const std::vector<std::pair<std::string, std::string>> &skipped() const { return skipped_; }
    /// (run directory, what is damaged) of the damaged runs skipped (skip_damaged).
    const std::vector<std::pair<std::string, std::string>> &damaged() const { return damaged_; }
    /// Whether a skipped run is an aggregate run of another task (a pack preparation).
    bool is_preparation(const std::string &run) const;
    /// The full paths of those pack preparations (their dry compaction is the paper's Table 1).
    std::vector<std::string> preparation_directories() const;

    nlohmann::json to_json() const;

  private:
    StudyAnalysisParameters settings_;
    std::string study_directory_;
    std::vector<AnalysedRun> runs_;
    std::vector<CreepExponents> exponents_;
    std::vector<ClassicLawTest> classic_;
    std::vector<ApparentFamily> families_;
    std::vector<Table2Record> table2_, table2_paper_;
    std::vector<std::pair<std::string, std::string>> skipped_, damaged_;
    std::vector<std::string> preparations_;

    void read_runs(const std::string &study_directory, const std::string &excluded);
    void assemble_table2();
    /// The (geometry, f_r) pairs of the runs, in Table 2's order.
    std::vector<std::pair<std::string, double>> table2_groups() const;
    /// The run whose xi_late both tables report, and its xi in `rec`.
    void set_reference_run(Table2Record &rec, const ApparentFamily *nf, const ApparentFamily *hf) const;
    /// table2_paper's record, from the same n and H families (nf, hf: null if none).
    Table2Record paper_record(const std::string &geometry, double fr, const ApparentFamily *nf,
                              const ApparentFamily *hf, const std::vector<ApparentFamily> &early_families) const;
  };
}  // namespace pscreep::analysis
