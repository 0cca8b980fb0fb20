#include "calibrate_command.h"

#include "calibrated_law.h"
#include "calibration_fit.h"
#include "calibration_parameters.h"
#include "fem_case_runner.h"
#include "report_writer.h"
#include "sweep.h"

#include "../common/input_error.h"
#include "../common/parameters.h"
#include "../common/run_directory.h"

#include <deal.II/base/mpi.h>

#include <filesystem>
#include <iostream>

namespace pscreep::calibration
{
  namespace
  {
    namespace fs = std::filesystem;

    nlohmann::json provenance(const dealii::ParameterHandler &prm, const CalibrationParameters &s,
                              const std::vector<ContactRunSeries> &series)
    {
      nlohmann::json p = fit_provenance(s, series);
      p["parameters"] = nlohmann::json::parse(fem_key(prm));
      return p;
    }

    /// The aggregate check (if enabled) into <report directory>/aggregate/; null otherwise.
    // The settings with the flat geometry fitted with the law, if the law file has one.
    CalibrationParameters with_fitted_geometry(CalibrationParameters s, const std::string &law_file)
    {
      if (auto fitted = fitted_flat_geometry(law_file)) s.geometry = fitted;
      return s;
    }

    nlohmann::json aggregate_check(dealii::ParameterHandler &prm, const AggregateCheckParameters &check,
                                   const std::string &law_file, const std::string &report_directory)
    {
      if (!check.enabled) return nullptr;
      return run_aggregate_check(check, prm, law_file, (fs::path(report_directory) / "aggregate").string());
    }

    class CalibrateCommand : public Command
    {
    public:
      std::string name() const override { return "calibrate"; }
      std::string summary() const override
      {
        return "fit eq. 7 to contact-FEM convergence trajectories; calibrated law file and error report (MPI parallel)";
      }
      bool runs_in_parallel() const override { return true; }
      void declare_parameters(dealii::ParameterHandler &prm) override { in_.add_parameters(prm); }

      int run(dealii::ParameterHandler &prm, const CommandOptions &options) override
      {
        const CalibrationParameters s = in_.settings();
        const std::vector<CalibrationCase> all = s.all_cases();
        const CaseRunner runner = make_fem_case_runner(prm, in_.fem, all);
        const bool root = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
        const std::string dir = options.output_directory;
        const std::unique_ptr<RunDirectory> out = open_on_rank_zero(dir, name(), run_claim(prm, options, {"cases/"}));
        if (root)
          {
            out->write_parameters(prm);
            std::cerr << "pscreep calibrate: " << s.cases.size() << " cases to fit and " << s.validation_cases.size()
                      << " held-out validation cases on " << dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD)
                      << " MPI rank(s); cache in " << dir << "/cases\n";
          }
        const SweepResult sweep =
          run_sweep(all, runner, (fs::path(dir) / "cases").string(), fem_key(prm), MPI_COMM_WORLD, std::cerr);
        if (!root) return 0;
        std::cerr << "pscreep calibrate: " << sweep.computed << " cases computed, " << sweep.reused
                  << " taken from the cache\n";

        const CalibrationFit calibration = fit_calibration(s, sweep.series);
        const Eq7FitResult &fit = calibration.fit;
        const std::vector<ContactRunSeries> fitted(sweep.series.begin(), sweep.series.begin() + s.cases.size());
        const ValidityRanges validity = covered_ranges(s.cases, fitted);
        const std::string law_file = out->file("calibrated_law.json");
        atomic_write_text(
          law_file,
          calibrated_law_json(fit, validity, provenance(prm, s, sweep.series), s.flat_geometry()).dump(2) + "\n");
        out->write_results([&](HDF5File &h5) { write_fit_data(s, calibration, h5); });

        const std::unique_ptr<RateLaw> calibrated = read_fitted_law(law_file);
        // The report is a run of its own in report/ (`pscreep report` makes it again).
        const RunDirectory report_directory(out->file("report"), "report", run_claim(prm, options));
        const nlohmann::json aggregate = aggregate_check(prm, in_.aggregate_check, law_file, out->file("report"));
        const nlohmann::json report =
          write_error_report(out->file("report"), with_fitted_geometry(s, law_file), sweep.series, *calibrated,
                             aggregate, provenance(prm, s, sweep.series));

        nlohmann::json summary;
        summary["calibrated_law_file"] = law_file;
        summary["coefficients"] = {
          {"alpha", fit.alpha}, {"beta", fit.beta}, {"transition_exponent", fit.transition_exponent}};
        summary["standard_errors"] = {
          {"alpha", fit.alpha_error}, {"beta", fit.beta_error}, {"transition_exponent", fit.transition_exponent_error}};
        for (const auto &[entry, value] : fit.coefficients) summary["coefficients"][plugin_json_key(entry)] = value;
        for (const auto &[entry, error] : fit.coefficient_errors)
          summary["standard_errors"][plugin_json_key(entry)] = error;
        summary["rate_law"] = calibrated->description();
        summary["objective"] = objective_name(s.fit);
        summary["flat_geometry"] = with_fitted_geometry(s, law_file).flat_geometry().description();
        if (fit.flat_fraction > 0.)
          summary["flat_fraction"] = {{"value", fit.flat_fraction}, {"standard_error", fit.flat_fraction_error}};
        summary["residuals"] = {{"quantity", fit.residual_quantity},
                                {"rms", fit.rms_residual},
                                {"median_abs", fit.median_abs_residual},
                                {"max_abs", fit.max_abs_residual},
                                {"n_samples", fit.residuals.size()}};
        summary["fit_iterations"] = fit.iterations;
        summary["cases"] = s.cases.size();
        summary["validation_cases"] = s.validation_cases.size();
        summary["cases_computed"] = sweep.computed;
        summary["cases_cached"] = sweep.reused;
        summary["report"] = report["matrix"];
        if (report.contains("validation")) summary["validation"] = report["validation"];
        summary["laws"] = report["laws"];
        if (!aggregate.is_null()) summary["aggregate_check"] = aggregate;
        summary["report_directory"] = out->file("report");
        out->write_summary(summary);
        std::cerr << "pscreep calibrate: alpha = " << fit.alpha << " +- " << fit.alpha_error << ", beta = " << fit.beta
                  << " +- " << fit.beta_error;
        for (const auto &[entry, value] : fit.coefficients)
          if (entry != "Alpha" && entry != "Beta") std::cerr << ", " << entry << " = " << value;
        if (fit.flat_fraction > 0.)
          std::cerr << ", flat fraction = " << fit.flat_fraction << " +- " << fit.flat_fraction_error;
        std::cerr << " (rms residual of " << fit.residual_quantity << " " << fit.rms_residual << "); law in "
                  << law_file << "\n";
        return 0;
      }

    private:
      CalibrationInput in_;
    };

    class ReportCommand : public Command
    {
    public:
      std::string name() const override { return "report"; }
      std::string summary() const override
      {
        return "eq. 7 error report from a calibration directory (cached cases; no FEM re-run)";
      }
      bool takes_run_directory() const override { return true; }
      void declare_parameters(dealii::ParameterHandler &prm) override { in_.add_parameters(prm); }

      int run(dealii::ParameterHandler &prm, const CommandOptions &options) override
      {
        const CalibrationParameters s = in_.settings();
        const std::string dir = options.run_directory;
        const std::string law_file = (fs::path(dir) / "calibrated_law.json").string();
        if (!fs::exists(law_file))
          throw InputError("'" + dir + "' holds no calibrated_law.json: run 'pscreep calibrate' to the end first");
        const std::unique_ptr<RateLaw> calibrated = read_fitted_law(law_file);
        const auto series = read_cached_cases(s.all_cases(), (fs::path(dir) / "cases").string());
        const RunDirectory out(options.output_directory, "report", run_claim(prm, options));
        const nlohmann::json aggregate = aggregate_check(prm, in_.aggregate_check, law_file, options.output_directory);
        write_error_report(options.output_directory, with_fitted_geometry(s, law_file), series, *calibrated, aggregate,
                           provenance(prm, s, series));
        return 0;
      }

    private:
      CalibrationInput in_;
    };
  }  // namespace

  std::unique_ptr<Command> make_calibrate_command() { return std::make_unique<CalibrateCommand>(); }
  std::unique_ptr<Command> make_report_command() { return std::make_unique<ReportCommand>(); }
}  // namespace pscreep::calibration
