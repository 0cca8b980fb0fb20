#include "analyze_command.h"

#include "analysis_tables.h"
#include "study_analysis.h"
#include "../common/input_error.h"
#include "../common/installation.h"
#include "../common/parameters.h"
#include "../common/run_directory.h"

#include <iostream>

namespace pscreep::analysis
{
  namespace
  {
    using dealii::ParameterHandler;
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;

    /// PNG figures and analysis.html by scripts/plot_analysis.py (installed with the
    /// executable); the tables are complete without them.
    void plot(const std::string &directory)
    {
      const ScriptRun run = run_installed_script("plot_analysis.py", directory);
      if (run == ScriptRun::not_installed)
        std::cerr << "pscreep analyze: warning: plot_analysis.py is not in share/pscreep next to this executable; "
                     "no figures (the tables are complete)\n";
      else if (run == ScriptRun::failed)
        std::cerr << "pscreep analyze: warning: the figures and analysis.html were not made (needs python3 with numpy "
                     "and matplotlib: scripts/install_dependencies.sh); the tables are complete\n";
    }

    class AnalyzeCommand : public Command
    {
    public:
      std::string name() const override { return "analyze"; }
      std::string summary() const override
      {
        return "constitutive analysis of a directory of creep runs: xi, n, H, m, Table 2, eq. 9 tests";
      }
      bool takes_run_directory() const override { return true; }
      bool reads_run_parameters() const override { return false; }
      bool can_skip_damaged() const override { return true; }

      void declare_parameters(ParameterHandler &prm) override { in_.add_parameters(prm); }

      int run(ParameterHandler &prm, const CommandOptions &options) override
      {
        analyze_study(prm, in_, options.run_directory, options.output_directory, options.skip_damaged,
                      options.overwrite);
        return 0;
      }

    private:
      AnalysisInput in_;
    };
  }  // namespace

  void AnalysisInput::add_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Analysis");
    add_parameter(prm, "Strain levels", strain_levels, "-", "Strains at which n, H and m are fitted across runs.",
                  dealii::Patterns::Anything());
    add_parameter(prm, "Smoothing half-width", settings.smoothing.half_width_decades, "decades",
                  "Half-width in log10 t of the local quadratic fits of ln eps(ln t) (at least this).", Double(0.));
    add_parameter(prm, "Smoothing minimum points", settings.smoothing.minimum_points, "-",
                  "The window is widened until it holds this many recorded states.", Integer(3));
    add_parameter(prm, "Early window strains", early_window, "-",
                  "The early power-law window runs from the time of the first strain to that of the second.",
                  dealii::Patterns::Anything());
    add_parameter(prm, "Late window decades", settings.windows.late_decades, "decades",
                  "The late power-law window is the last this many decades of time of each run.", Double(0.));
    add_parameter(prm, "Late window", settings.windows.late_window,
                  {{"last decades", ExponentWindowParameters::LateWindow::last_decades},
                   {"after crossover", ExponentWindowParameters::LateWindow::after_crossover}},
                  "-",
                  "last decades: the last `Late window decades` of each run; after crossover: from `Crossover "
                  "factor` times the time where the early and the last-decades late power laws meet, to the end.");
    add_parameter(prm, "Crossover factor", settings.windows.crossover_factor, "-",
                  "With `Late window = after crossover`: the late window starts this many times after the crossover.",
                  Double(1.));
    add_parameter(prm, "Classic law from strain", settings.classic_law.from_strain, "-",
                  "The eq. 9 / 1-over-rate fits use each run from this strain to its end.", Double(0.));
    add_parameter(prm, "Paper early strain", settings.paper_early_strain, "-",
                  "table2_paper's H_0 and n_0 are the fixed-strain H and n at this strain (the early regime).",
                  Double(0.));
    add_parameter(prm, "Figures", figures, "-",
                  "PNG figures and analysis.html (python3 with matplotlib; scripts/plot_analysis.py).");
    prm.leave_subsection();
  }

  StudyAnalysisParameters AnalysisInput::validated() const
  {
    StudyAnalysisParameters s = settings;
    strain_levels.check("Analysis/Strain levels");
    s.strain_levels = strain_levels.values;
    early_window.check("Analysis/Early window strains");
    const std::vector<double> &early = early_window.values;
    for (double e : s.strain_levels)
      if (!(e > 0. && e < 1.)) throw_out_of_range("Analysis/Strain levels", e, "0 < strain < 1");
    if (early.size() != 2 || !(early[0] > 0. && early[1] > early[0] && early[1] < 1.))
      throw InputError("Analysis/Early window strains must be two strains 0 < begin < end < 1");
    s.windows.early_strain_begin = early[0];
    s.windows.early_strain_end = early[1];
    require_positive("Analysis/Smoothing half-width", s.smoothing.half_width_decades, "decades");
    require_positive("Analysis/Late window decades", s.windows.late_decades, "decades");
    require_positive("Analysis/Classic law from strain", s.classic_law.from_strain, "");
    if (!(s.paper_early_strain > 0. && s.paper_early_strain < 1.))
      throw_out_of_range("Analysis/Paper early strain", s.paper_early_strain, "0 < strain < 1");
    return s;
  }

  void analyze_study(const ParameterHandler &prm, const AnalysisInput &in, const std::string &study_directory,
                     const std::string &output_directory, bool skip_damaged, bool overwrite,
                     const std::vector<std::string> &only_runs)
  {
    StudyAnalysisParameters settings = in.validated();
    settings.skip_damaged = skip_damaged;
    settings.only_runs = only_runs;
    const StudyAnalysis analysis(study_directory, output_directory, settings);
    // The analysis is the same run whatever command made it: only its own settings count.
    CommandOptions options;
    options.overwrite = overwrite;
    RunClaim claim = run_claim(prm, options);
    claim.parameters = {{"Analysis", claim.parameters["Analysis"]}};
    RunDirectory out(output_directory, "analyze", claim);
    out.write_parameters(prm);
    write_analysis_tables(analysis, out.directory());
    if (in.figures) plot(out.directory());
    for (const auto &[run, why] : analysis.skipped())
      if (!analysis.is_preparation(run))
        std::cerr << "pscreep analyze: warning: skipped " << run << ": " << why << "\n";
    const nlohmann::json tables = analysis.to_json();
    out.write_summary({{"study_directory", study_directory},
                       {"runs", analysis.runs().size()},
                       {"skipped_runs", analysis.skipped().size()},
                       {"table2", tables["table2"]},
                       {"table2_paper", tables["table2_paper"]},
                       {"files",
                        {"analysis.json", "table2.md", "runs.csv", "apparent_parameters.csv", "classic_law.csv",
                         "curves/", "analysis.html", "*.png"}}});
    std::cout << table2_markdown(analysis);
    std::cerr << "pscreep analyze: " << analysis.runs().size() << " runs analysed (" << analysis.skipped().size()
              << " skipped); results in " << out.directory() << "/ (page: " << out.directory() << "/analysis.html)\n";
  }

  std::unique_ptr<Command> make_analyze_command() { return std::make_unique<AnalyzeCommand>(); }
}  // namespace pscreep::analysis
