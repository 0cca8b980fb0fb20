#include "calibrate_command.h"

#include "calibrated_law.h"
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

namespace pscreep
{
  namespace
  {
    namespace fs = std::filesystem;

    nlohmann::json provenance(const dealii::ParameterHandler &prm, const CalibrationSettings &s,
                              const std::vector<ContactRunSeries> &series)
    {
      nlohmann::json cases = nlohmann::json::array();
      for (const CalibrationCase &c : s.cases) cases.push_back(c.id());
      return {{"code_version", code_version()},
              {"created_utc", utc_timestamp()},
              {"fem", series.empty() ? "" : series.front().fem_description},
              {"cases", cases},
              {"samples_per_case", s.samples_per_case},
              {"parameters", nlohmann::json::parse(fem_key(prm))}};
    }

    class CalibrateCommand : public Command
    {
    public:
      std::string name() const override { return "calibrate"; }
      std::string summary() const override
      {
        return "fit eq. 7 to contact-FEM evolutions; calibrated law file and error report (MPI parallel)";
      }
      bool runs_in_parallel() const override { return true; }
      void declare_parameters(dealii::ParameterHandler &prm) const override { declare_calibration_parameters(prm); }

      int run(dealii::ParameterHandler &prm, const CommandOptions &options) const override
      {
        const CalibrationSettings s = parse_calibration_parameters(prm);
        const CaseRunner runner = make_fem_case_runner(prm, s.cases);
        const bool root = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
        const std::string dir = options.output_directory;
        std::unique_ptr<RunDirectory> out;
        if (root)
          {
            out = std::make_unique<RunDirectory>(dir, name());
            out->write_parameters(prm);
            std::cerr << "pscreep calibrate: " << s.cases.size() << " cases on "
                      << dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) << " MPI rank(s); cache in " << dir
                      << "/cases\n";
          }
        const SweepResult sweep = run_sweep(s.cases, runner, (fs::path(dir) / "cases").string(), fem_key(prm),
                                            MPI_COMM_WORLD, std::cerr);
        if (!root) return 0;
        std::cerr << "pscreep calibrate: " << sweep.computed << " cases computed, " << sweep.reused
                  << " taken from the cache\n";

        std::vector<RateSample> samples;
        std::vector<double> sample_case;
        for (std::size_t i = 0; i < s.cases.size(); ++i)
          {
            const auto cs = fit_samples(s.cases[i], sweep.series[i], s.material, s.samples_per_case);
            samples.insert(samples.end(), cs.begin(), cs.end());
            sample_case.insert(sample_case.end(), cs.size(), double(i));
          }
        const Eq7FitResult fit = fit_eq7(samples, s.fit);
        const ValidityRanges validity = covered_ranges(s.cases, sweep.series);
        const std::string law_file = out->file("calibrated_law.json");
        atomic_write_text(law_file, calibrated_law_json(fit, validity, provenance(prm, s, sweep.series)).dump(2) + "\n");

        out->write_results([&](HDF5File &h5) {
          std::vector<double> a, rate, T, res;
          for (std::size_t i = 0; i < samples.size(); ++i)
            {
              a.push_back(samples[i].radius);
              rate.push_back(samples[i].rate);
              T.push_back(samples[i].kinetics.temperature);
              res.push_back(fit.residuals[i]);
            }
          h5.write("/fit_samples/contact_radius", a, "m");
          h5.write("/fit_samples/fem_rate", rate, "m/s");
          h5.write("/fit_samples/temperature", T, "K");
          h5.write("/fit_samples/case_index", sample_case, "1");
          h5.write("/fit_samples/residual_ln_rate", res, "1");
        });

        const Eq7RateLaw calibrated = Eq7RateLaw::from_calibrated_file(law_file, "calibrated law file");
        const nlohmann::json report = write_error_report(out->file("report"), s, sweep.series, calibrated);

        nlohmann::json summary;
        summary["calibrated_law_file"] = law_file;
        summary["coefficients"] = {{"alpha", fit.alpha}, {"beta", fit.beta}, {"transition_exponent", fit.transition_exponent}};
        summary["standard_errors"] = {{"alpha", fit.alpha_error}, {"beta", fit.beta_error},
                                      {"transition_exponent", fit.transition_exponent_error}};
        summary["residuals_ln_rate"] = {{"rms", fit.rms_residual}, {"median_abs", fit.median_abs_residual},
                                        {"max_abs", fit.max_abs_residual}, {"n_samples", samples.size()}};
        summary["fit_iterations"] = fit.iterations;
        summary["cases"] = s.cases.size();
        summary["cases_computed"] = sweep.computed;
        summary["cases_cached"] = sweep.reused;
        summary["report"] = report["matrix"];
        summary["report_directory"] = out->file("report");
        out->write_summary(summary);
        std::cerr << "pscreep calibrate: alpha = " << fit.alpha << " +- " << fit.alpha_error << ", beta = " << fit.beta
                  << " +- " << fit.beta_error << " (rms ln-rate residual " << fit.rms_residual << "); law in "
                  << law_file << "\n";
        return 0;
      }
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
      void declare_parameters(dealii::ParameterHandler &prm) const override { declare_calibration_parameters(prm); }

      int run(dealii::ParameterHandler &prm, const CommandOptions &options) const override
      {
        const CalibrationSettings s = parse_calibration_parameters(prm);
        const std::string dir = options.run_directory;
        const std::string law_file = (fs::path(dir) / "calibrated_law.json").string();
        if (!fs::exists(law_file))
          throw InputError("'" + dir + "' holds no calibrated_law.json: run 'pscreep calibrate' to the end first");
        const Eq7RateLaw calibrated = Eq7RateLaw::from_calibrated_file(law_file, "calibrated law file");
        const auto series = read_cached_cases(s.cases, (fs::path(dir) / "cases").string());
        write_error_report(options.output_directory, s, series, calibrated);
        return 0;
      }
    };
  }  // namespace

  std::unique_ptr<Command> make_calibrate_command() { return std::make_unique<CalibrateCommand>(); }
  std::unique_ptr<Command> make_report_command() { return std::make_unique<ReportCommand>(); }
}  // namespace pscreep
