// `pscreep study` end to end on examples/study_small.prm (60 spheres and 10-grain chains,
// 2 temperatures x 2 pressures, f_r = 1): the runs are made in the documented layout and
// analysed (finite n and H for the 3-D aggregate and the chains); a second start reuses every
// run; a study SIGKILLed inside a 3-D run resumes (the pack reused, the run from its
// checkpoint) to the same analysis; two MPI ranks give the same analysis as one.
#include "../cli_helpers.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <set>

namespace fs = std::filesystem;
using pscreep_test::run_pscreep;
using pscreep_test::slurp;

namespace
{
  const std::string study = pscreep_test::example("study_small.prm");

  nlohmann::json json_file(const fs::path &p) { return nlohmann::json::parse(slurp(p.string())); }

  std::size_t count(const std::string &text, const std::string &what)
  {
    std::size_t n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
  }

  /// The uninterrupted one-rank study, made once for the tests of this file.
  const fs::path &reference_study()
  {
    static const fs::path dir = "study_one";
    static bool made = false;
    if (!made)
      {
        fs::remove_all(dir);
        const auto r = run_pscreep("study " + study + " --output " + dir.string(), "", "study_one");
        EXPECT_EQ(r.status, 0) << r.err;
        // the study's own pack preparation is skipped by the analysis without a warning
        EXPECT_EQ(r.err.find("warning: skipped"), std::string::npos) << r.err;
        made = true;
      }
    return dir;
  }

  /// The small study from scratch in `dir`, with the --set arguments `settings`.
  pscreep_test::CliResult fresh_study(const fs::path &dir, const std::string &settings)
  {
    fs::remove_all(dir);
    return run_pscreep("study " + study + " --output " + dir.string() + " " + settings, "", dir.string());
  }

  /// What must not depend on how the study was run: the analysis and each run's results.
  void expect_same_results(const fs::path &a, const fs::path &b)
  {
    const auto ja = json_file(a / "analyze/analysis.json"), jb = json_file(b / "analyze/analysis.json");
    EXPECT_EQ(ja["runs"], jb["runs"]);
    EXPECT_EQ(ja["table2"], jb["table2"]);
    EXPECT_EQ(ja["apparent_parameters"], jb["apparent_parameters"]);
    for (const auto &run : ja["runs"])
      {
        const std::string name = run["name"];
        auto sa = json_file(a / name / "summary.json"), sb = json_file(b / name / "summary.json");
        // Wall times, and the solver work counters that a checkpoint does not carry (a resumed
        // run counts its factorisations and stages from the resume on).
        for (auto *s : {&sa, &sb})
          for (const char *k : {"seconds", "finished_utc", "code_version", "factorizations",
                                "stages_converged_by_chord_steps", "stages_finished_by_newton"})
            s->erase(k);
        EXPECT_EQ(sa, sb) << name;
      }
  }
}  // namespace

TEST(StudyCli, SmallStudyRunsInTheAnalysedLayout)
{
  const fs::path dir = reference_study();
  const auto s = json_file(dir / "summary.json");
  ASSERT_EQ(s["runs"].size(), 7u) << s.dump(1);  // the pack, 3 aggregate and 3 chain runs
  EXPECT_EQ(s["runs"][0]["name"], "pack");
  for (const auto &r : s["runs"]) EXPECT_EQ(r["status"], "computed") << r.dump();
  EXPECT_NE(s["rate_law"].get<std::string>().find("eq. 7"), std::string::npos) << s["rate_law"];
  EXPECT_TRUE(fs::exists(dir / "parameters.prm"));
  for (const char *run : {"3d_fr1_T873_p80MPa_r40um", "3d_fr1_T823_p80MPa_r40um", "3d_fr1_T873_p40MPa_r40um"})
    for (const char *f : {"parameters.prm", "summary.json", "results.h5", "checkpoint.h5", "run.log"})
      EXPECT_TRUE(fs::exists(dir / run / f)) << run << "/" << f;
  for (const char *run : {"1d_oedometric_fr1_T873_p80MPa_r40um", "1d_oedometric_fr1_T823_p80MPa_r40um",
                          "1d_oedometric_fr1_T873_p40MPa_r40um"})
    EXPECT_TRUE(fs::exists(dir / run / "results.h5")) << run;
  // Each run is an ordinary `pscreep aggregate` / `pscreep chain` run of its conditions.
  const std::string prm = slurp((dir / "3d_fr1_T823_p80MPa_r40um/parameters.prm").string());
  EXPECT_NE(prm.find("set Temperature "), std::string::npos);
  EXPECT_NE(prm.find("= 823"), std::string::npos);
  EXPECT_NE(prm.find((fs::absolute(dir) / "pack/prepared_pack.h5").lexically_normal().string()), std::string::npos);

  const auto a = json_file(dir / "analyze/analysis.json");
  ASSERT_EQ(a["runs"].size(), 6u);
  ASSERT_EQ(a["skipped_runs"].size(), 1u);  // the pack preparation: not a creep run
  EXPECT_EQ(a["skipped_runs"][0]["run"], "pack");
  ASSERT_EQ(a["table2"].size(), 2u);
  for (const auto &t : a["table2"])
    {
      std::cout << "MEASURED study table2: " << t.dump() << "\n";
      for (const char *k : {"n0", "n_inf", "H0_kJ_per_mol", "H_inf_kJ_per_mol", "xi_late"})
        ASSERT_TRUE(t[k].is_number()) << k << ": " << t.dump();
      EXPECT_GT(t["H0_kJ_per_mol"].get<double>(), 10.);  // the eq. 7 kinetics: tens of kJ/mol
      EXPECT_LT(t["H0_kJ_per_mol"].get<double>(), 200.);
      EXPECT_GT(t["n0"].get<double>(), 0.);
      EXPECT_LT(t["n0"].get<double>(), 5.);
      EXPECT_EQ(t["reference_run"], t["geometry"].get<std::string>() + "_fr1_T873_p80MPa_r40um");
    }
  EXPECT_EQ(a["table2"][0]["geometry"], "3d");
  EXPECT_EQ(a["table2"][1]["geometry"], "1d_oedometric");
}

TEST(StudyCli, SecondStartReusesEveryRun)
{
  const fs::path dir = reference_study();
  const auto before = fs::last_write_time(dir / "3d_fr1_T873_p80MPa_r40um/results.h5");
  const auto r = run_pscreep("study " + study + " --output " + dir.string(), "", "study_again");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(count(r.err, ": cached "), 7u) << r.err;
  EXPECT_EQ(count(r.err, ": started "), 0u) << r.err;
  EXPECT_EQ(fs::last_write_time(dir / "3d_fr1_T873_p80MPa_r40um/results.h5"), before);
  const auto s = json_file(dir / "summary.json");
  for (const auto &run : s["runs"]) EXPECT_EQ(run["status"], "cached");
}

TEST(StudyCli, KilledStudyResumesToTheSameResults)
{
  const fs::path dir = "study_killed";
  fs::remove_all(dir);
  // The first 3-D run kills the whole study after its 12th step (checkpoint at step 10).
  const auto killed =
    run_pscreep("study " + study + " --output " + dir.string(), "PSCREEP_TEST_KILL_AFTER_STEPS=12 ", "study_killed");
  ASSERT_EQ(killed.status, 128 + 9) << killed.err;
  EXPECT_FALSE(fs::exists(dir / "analyze"));
  const auto resumed = run_pscreep("study " + study + " --output " + dir.string(), "", "study_resumed");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(count(resumed.err, ": cached pack"), 1u) << resumed.err;
  EXPECT_EQ(count(resumed.err, ": cached 1d_oedometric"), 3u) << resumed.err;  // the chains ran first
  EXPECT_EQ(count(resumed.err, ": resumed 3d_fr1_T873_p80MPa"), 1u) << resumed.err;
  EXPECT_NE(slurp((dir / "3d_fr1_T873_p80MPa_r40um/run.log").string()).find("resuming from"), std::string::npos);
  expect_same_results(reference_study(), dir);
}

TEST(StudyCli, TwoRanksGiveTheSameResultsAsOne)
{
  if (std::system("command -v mpirun > /dev/null 2>&1") != 0) GTEST_SKIP() << "no mpirun";
  const fs::path dir = "study_mpi";
  fs::remove_all(dir);
  const auto r =
    run_pscreep("study " + study + " --output " + dir.string(),
                "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np 2 ", "study_mpi");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto s = json_file(dir / "summary.json");
  EXPECT_EQ(s["ranks"], 2);
  std::set<int> ranks;
  for (const auto &run : s["runs"]) ranks.insert(run["rank"].get<int>());
  EXPECT_EQ(ranks, (std::set<int>{0, 1})) << s.dump(1);  // both ranks worked
  expect_same_results(reference_study(), dir);
}

// A run whose results.h5 is damaged (here truncated) stops the analysis, naming it, unless
// --skip-damaged lists it; a second start of the study runs it again, to the same results.
// A damaged shared pack stops the study before any run is touched.
TEST(StudyCli, DamagedRunsAreRunAgainAndADamagedPackStopsTheStudy)
{
  const fs::path dir = "study_damaged";  // a study of its own: a copied one's 3-D runs name another pack
  fs::remove_all(dir);
  ASSERT_EQ(run_pscreep("study " + study + " --output " + dir.string(), "", "damaged_first").status, 0);
  const std::string run = "1d_oedometric_fr1_T873_p80MPa_r40um";
  const fs::path results = dir / run / "results.h5";
  fs::resize_file(results, fs::file_size(results) / 2);

  auto r = run_pscreep("analyze " + dir.string() + " --output study_damaged_analysis", "", "damaged_analyze");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(run), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--skip-damaged"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists("study_damaged_analysis"));
  r = run_pscreep("analyze " + dir.string() +
                    " --output study_damaged_analysis --skip-damaged --set "
                    "'Analysis/Figures=false'",
                  "", "damaged_analyze");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto a = json_file("study_damaged_analysis/analysis.json");
  ASSERT_EQ(a["damaged_runs"].size(), 1u) << a["damaged_runs"];
  EXPECT_EQ(a["damaged_runs"][0]["run"], run);

  r = run_pscreep("study " + study + " --output " + dir.string(), "", "damaged_study");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(count(r.err, ": started again (damaged) " + run), 1u) << r.err;
  EXPECT_EQ(count(r.err, ": cached "), 6u) << r.err;
  expect_same_results(reference_study(), dir);

  const fs::path pack = dir / "pack/prepared_pack.h5";
  fs::resize_file(pack, fs::file_size(pack) / 2);
  const auto before = pscreep_test::snapshot(dir.string());
  r = run_pscreep("study " + study + " --output " + dir.string(), "", "damaged_pack");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("prepared pack"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("damaged"), std::string::npos) << r.err;
  EXPECT_TRUE(pscreep_test::snapshot(dir.string()) == before) << "a run was touched";
}

TEST(StudyCli, AFailedRunIsNamedAndDoesNotStopTheOthers)
{
  // An equilibrium allowed one iteration cannot prepare the pack (ConvergenceError): the pack
  // and the three 3-D runs that need it fail, each named on one line; the chains still run.
  const fs::path dir = "study_failed";
  fs::remove_all(dir);
  const auto r = run_pscreep("study " + study + " --output " + dir.string() +
                               " --set 'Equilibrium/Maximum iterations=1' --set 'Study/Analyze=false'",
                             "", "study_failed");
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("FAILED pack"), std::string::npos) << r.err;
  EXPECT_EQ(count(r.err, "FAILED 3d_"), 3u) << r.err;
  EXPECT_EQ(count(r.err, "finished 1d_oedometric"), 3u) << r.err;  // the chains ran
  EXPECT_NE(r.err.find("pscreep study: error: 4 of 7 failed: pack, 3d_"), std::string::npos) << r.err;
}

TEST(StudyCli, GrainSizeSeriesScalesThePackAndTheChains)
{
  // Radii 20 and 40 um at 873 K, 80 MPa: the 3-D run at 20 um is the reference pack scaled by
  // s = 0.5 (same initial porosity: eqs. 5-6 leave p_c-strain unchanged), the chains get
  // r = 20 um and flats halved; the analysis fits m from each pair.
  const fs::path dir = "study_radii";
  const auto r = fresh_study(dir, "--set 'Study/Geometries=3d, 1d_isostatic' --set 'Study/Temperatures=' "
                                  "--set 'Study/Pressures=' --set 'Study/Mean radii=20e-6, 40e-6'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto a = json_file(dir / "analyze/analysis.json");
  ASSERT_EQ(a["runs"].size(), 4u);
  const auto s20 = json_file(dir / "3d_fr1_T873_p80MPa_r20um/summary.json");
  const auto s40 = json_file(dir / "3d_fr1_T873_p80MPa_r40um/summary.json");
  EXPECT_EQ(s20["grain_size_scaling"], 0.5);
  EXPECT_NEAR(s20["initial_porosity"].get<double>(), s40["initial_porosity"].get<double>(), 1e-8);
  EXPECT_NEAR(s20["initial_box_side"].get<double>(), 0.5 * s40["initial_box_side"].get<double>(),
              1e-10 * s40["initial_box_side"].get<double>());
  const std::string chain = slurp((dir / "1d_isostatic_fr1_T873_p80MPa_r20um/parameters.prm").string());
  EXPECT_NE(chain.find("set Initial grain-grain flat radius = 1.25e-06"), std::string::npos) << chain;
  EXPECT_NE(chain.find("set Loading mode                    = isostatic"), std::string::npos) << chain;
  std::size_t m_families = 0;
  for (const auto &f : a["apparent_parameters"])
    if (f["quantity"] == "m")
      {
        ++m_families;
        const auto &v = f["values"][0];
        std::cout << "MEASURED m " << f["geometry"] << ": " << v.dump() << "\n";
        ASSERT_TRUE(v["value"].is_number()) << f.dump();
        EXPECT_GT(v["value"].get<double>(), 0.5);  // eq. 7: between reaction (1) and diffusion (3) control
        EXPECT_LT(v["value"].get<double>(), 3.5);
      }
  EXPECT_EQ(m_families, 2u) << a["apparent_parameters"].dump();
}

TEST(StudyCli, LoadingPathsAreGeometriesOfTheMatrix)
{
  // 3d and 3d_oedometric at 40 and 80 MPa: the oedometric runs get Loading/Path = oedometric,
  // their conditions say so, and the analysis fits n to each geometry apart.
  const fs::path dir = "study_paths";
  const auto r = fresh_study(
    dir, "--set 'Study/Geometries=3d, 3d_oedometric' --set 'Study/Temperatures=' --set 'Study/Pressures=40e6, 80e6'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto oed = json_file(dir / "3d_oedometric_fr1_T873_p80MPa_r40um/summary.json");
  EXPECT_EQ(oed["loading_path"], "oedometric");
  EXPECT_EQ(oed["conditions"]["geometry"], "3d_oedometric");
  EXPECT_EQ(oed["final"]["strain_per_axis"][0].get<double>(), 0.);
  EXPECT_EQ(json_file(dir / "3d_fr1_T873_p80MPa_r40um/summary.json")["loading_path"], "isostatic");
  const std::string prm = slurp((dir / "3d_oedometric_fr1_T873_p80MPa_r40um/parameters.prm").string());
  EXPECT_NE(prm.find("set Path"), std::string::npos) << prm;
  EXPECT_NE(prm.find("oedometric"), std::string::npos) << prm;
  const auto a = json_file(dir / "analyze/analysis.json");
  ASSERT_EQ(a["runs"].size(), 4u);
  std::set<std::string> with_n;
  for (const auto &f : a["apparent_parameters"])
    if (f["quantity"] == "n" && f["values"][0]["value"].is_number()) with_n.insert(f["geometry"].get<std::string>());
  EXPECT_EQ(with_n, (std::set<std::string>{"3d", "3d_oedometric"})) << a["apparent_parameters"].dump();
}

// A study never deletes a finished run: another matrix in the same directory, or a run made
// with other settings, is refused before any run is touched; with --overwrite the runs both
// plan are reused and only the earlier study's other runs are removed.
TEST(StudyCli, AnotherMatrixIsRefusedUnlessOverwrite)
{
  const fs::path dir = "study_other";
  fs::remove_all(dir);
  auto r = run_pscreep("study " + study + " --output " + dir.string(), "", "study_other");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto before = pscreep_test::snapshot(dir.string());
  const std::string other = "study " + study + " --set 'Study/Temperatures=873' --output " + dir.string();
  r = run_pscreep(other, "", "study_other");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("Study/Temperatures = 823, 873 there, 873 here"), std::string::npos) << r.err;
  EXPECT_TRUE(pscreep_test::snapshot(dir.string()) == before) << "a refused study changed the directory";

  // A run whose parameters.prm says other settings (an edited or older run): refused too.
  const fs::path edited = dir / "1d_oedometric_fr1_T873_p40MPa_r40um/parameters.prm";
  const std::string prm = slurp(edited.string());
  std::ofstream(edited) << prm << "\nsubsection Chain\n  set Number of grains = 11\nend\n";
  r = run_pscreep("study " + study + " --output " + dir.string(), "", "study_other");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("1d_oedometric_fr1_T873_p40MPa_r40um"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--overwrite"), std::string::npos) << r.err;
  std::ofstream(edited) << prm;

  r = run_pscreep(other + " --overwrite", "", "study_other");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(count(r.err, ": cached "), 5u) << r.err;
  EXPECT_EQ(count(r.err, ": started "), 0u) << r.err;
  EXPECT_FALSE(fs::exists(dir / "3d_fr1_T823_p80MPa_r40um"));
  EXPECT_EQ(json_file(dir / "analyze/analysis.json")["runs"].size(), 4u);
}
