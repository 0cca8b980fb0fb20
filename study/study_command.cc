#include "study_command.h"

#include "../analysis/analyze_command.h"

#include "study_runner.h"
#include "../common/input_error.h"
#include "../common/parameters.h"
#include "../common/rate_law.h"
#include "../common/run_directory.h"

#include <deal.II/base/mpi.h>

#include <chrono>
#include <filesystem>
#include <iostream>

namespace pscreep::study
{
  namespace
  {
    using dealii::ParameterHandler;

    nlohmann::json run_json(const PlannedRun &p, const StudyRecord &r)
    {
      nlohmann::json j = {{"name", p.name},
                          {"status", to_string(r.status)},
                          {"wall_seconds", r.seconds},
                          {"rank", r.rank},
                          {"expected_cost", p.cost}};
      if (p.is_pack) j["geometry"] = "pack preparation";
      else
        j.update({{"geometry", p.run.geometry},
                  {"temperature_K", p.run.temperature},
                  {"pressure_Pa", p.run.pressure},
                  {"film_retardation", p.run.retardation},
                  {"mean_radius_m", p.run.radius}});
      return j;
    }

    class StudyCommand : public Command
    {
    public:
      std::string name() const override { return "study"; }
      std::string summary() const override
      {
        return "a matrix of aggregate and chain creep runs (cached, resumable, MPI), then their analysis";
      }
      bool runs_in_parallel() const override { return true; }
      bool can_skip_damaged() const override { return true; }

      void declare_parameters(ParameterHandler &prm) override
      {
        planner_.declare_parameters(prm);
        prm.enter_subsection("Study");
        add_parameter(prm, "Analyze", analyze_, "-",
                      "At the end, `pscreep analyze` of the study directory (into <study>/analyze/).");
        prm.leave_subsection();
        analysis_.add_parameters(prm);
        rate_law_.add_parameters(prm);  // the runs' own law, for the log and summary.json
      }

      int run(ParameterHandler &prm, const CommandOptions &options) override
      {
        const auto t0 = std::chrono::steady_clock::now();
        const MPI_Comm comm = MPI_COMM_WORLD;
        const bool root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
        const std::string dir = options.output_directory;
        // 1. Every run planned and validated by its command; nothing is written before.
        analysis_.validated();
        const bool analyze = analyze_;
        const std::string rate_law = create_rate_law(rate_law_)->description();
        const std::vector<PlannedRun> runs = planner_.plan(prm, dir);
        require_intact_pack(runs);
        // The planned runs are the study's caches: kept through a rerun or --overwrite.
        std::vector<std::string> planned, analysed;
        for (const PlannedRun &p : runs)
          {
            planned.push_back(std::filesystem::relative(p.directory, dir).generic_string() + "/");
            analysed.push_back(std::filesystem::relative(p.directory, dir).string());
          }
        const std::unique_ptr<RunDirectory> out = open_on_rank_zero(dir, name(), run_claim(prm, options, planned));
        require_no_replaced_runs(runs, options.overwrite);
        if (root)
          {
            out->write_parameters(prm);
            keep_run_directory_changes(RunEnd::running);  // the runs below open their own directories
            std::cerr << "pscreep study: " << runs.size() << " runs in " << dir << "/ on "
                      << dealii::Utilities::MPI::n_mpi_processes(comm) << " rank(s); " << rate_law << std::endl;
          }
        // 2. The runs.
        const std::vector<StudyRecord> records = run_study(runs, comm, std::cerr, options.overwrite);
        std::vector<std::string> failed;
        for (std::size_t i = 0; i < runs.size(); ++i)
          if (records[i].status == RunStatus::failed) failed.push_back(runs[i].name);
        if (!root) return failed.empty() ? 0 : 3;

        // 3. The analysis of the finished runs, the study's summary.
        nlohmann::json summary;
        if (analyze && failed.size() < runs.size())
          {
            try
              {
                analysis::analyze_study(prm, analysis_, dir, (std::filesystem::path(dir) / "analyze").string(),
                                        options.skip_damaged, options.overwrite, analysed);
                keep_run_directory_changes();
                summary["analysis_directory"] = "analyze";
              }
            catch (const std::exception &e)
              {
                undo_run_directory_changes();
                std::cerr << "pscreep study: the analysis failed: " << e.what() << std::endl;
                summary["analysis_error"] = e.what();
                failed.push_back("analyze");
              }
          }
        nlohmann::json list = nlohmann::json::array();
        for (std::size_t i = 0; i < runs.size(); ++i) list.push_back(run_json(runs[i], records[i]));
        summary["runs"] = list;
        summary["failed"] = failed;
        summary["rate_law"] = rate_law;
        summary["ranks"] = dealii::Utilities::MPI::n_mpi_processes(comm);
        summary["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        RunDirectory(dir, name()).write_summary(summary);
        keep_run_directory_changes();
        if (failed.empty())
          {
            std::cerr << "pscreep study: " << runs.size() << " runs complete; results in " << dir << "/\n";
            return 0;
          }
        std::string names;
        for (const auto &f : failed) names += (names.empty() ? "" : ", ") + f;
        std::cerr << "pscreep study: error: " << failed.size() << " of " << runs.size() << " failed: " << names
                  << " (the others are complete; run the study again to retry)\n";
        return 3;
      }

    private:
      StudyPlanner planner_;
      bool analyze_ = true;
      analysis::AnalysisInput analysis_;
      RateLawParameters rate_law_;
    };
  }  // namespace

  std::unique_ptr<Command> make_study_command() { return std::make_unique<StudyCommand>(); }
}  // namespace pscreep::study
