#include "report_writer.h"

#include "aggregate_check.h"
#include "calibration_fit.h"
#include "compared_laws.h"
#include "error_report.h"

#include "../common/input_error.h"
#include "../common/installation.h"
#include "../common/run_directory.h"

#include <filesystem>
#include <iostream>

namespace pscreep::calibration
{
  nlohmann::json write_error_report(const std::string &directory, const CalibrationParameters &settings,
                                    const std::vector<ContactRunSeries> &series, const RateLaw &calibrated_law,
                                    const nlohmann::json &aggregate_check, const nlohmann::json &provenance)
  {
    const laws::Eq7RateLaw default_law;
    const std::size_t n = settings.cases.size();
    if (series.size() != n + settings.validation_cases.size())
      throw InputError("error report: " + std::to_string(series.size()) + " FEM series for " +
                       std::to_string(n + settings.validation_cases.size()) + " cases");
    std::vector<ReportedLaw> laws = {reported_law("eq7_default", default_law, settings.flat_geometry()),
                                     reported_law("eq7_calibrated", calibrated_law, settings.flat_geometry())};
    laws[0].about = {{"origin", "eq. 7 with its default coefficients"}};
    laws[1].about = {{"origin", "the calibrated law of the run"}};
    for (ReportedLaw &l : compared_laws(settings, series, (std::filesystem::path(directory) / "compared_laws").string(),
                                        provenance.is_null() ? fit_provenance(settings, series) : provenance))
      laws.push_back(std::move(l));
    const ErrorReport report = make_error_report(settings.cases, {series.begin(), series.begin() + n},
                                                 settings.validation_cases, {series.begin() + n, series.end()},
                                                 settings.material, laws, settings.report_convergence_fractions);
    RunDirectory out(directory, "report");
    out.write_results([&](HDF5File &h5) { write_error_report_h5(report, h5); }, "report.h5");
    nlohmann::json summary = error_report_summary(report);
    summary["default_law"] = default_law.description();
    summary["calibrated_law"] = calibrated_law.description();
    summary["flat_geometry"] = settings.flat_geometry().description();
    if (!aggregate_check.is_null()) summary["aggregate_check"] = aggregate_check;
    out.write_summary(summary);
    atomic_write_text(out.file("report.md"),
                      error_report_markdown(report, summary) +
                        (aggregate_check.is_null() ? "" : "\n" + aggregate_check_markdown(aggregate_check)));

    // The script is installed with the executable (common/installation.h).
    const ScriptRun run = run_installed_script("plot_eq7_report.py", directory);
    if (run == ScriptRun::not_installed)
      std::cerr << "pscreep report: warning: plot_eq7_report.py is not in share/pscreep next to this executable; "
                   "report.md and summary.json are complete\n";
    else if (run == ScriptRun::failed)
      std::cerr << "pscreep report: warning: the figures and report.html were not made (needs python3 with h5py and "
                   "matplotlib: scripts/install_dependencies.sh); report.md and summary.json are complete\n";
    std::cerr << "pscreep report: eq. 7 error report in " << directory
              << "/report.html (and report.md, summary.json)\n";
    return summary;
  }
}  // namespace pscreep::calibration
