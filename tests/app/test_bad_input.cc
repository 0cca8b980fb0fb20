// The input surface of every command, fuzzed: mutated .prm files, --set misuse, values that
// are not finite numbers, counts and sizes that would never end, corrupted HDF5 inputs
// (prepared packs, checkpoints, cached calibration cases) and corrupted law files.
// Every case must end within seconds with exit status 2 and ONE error line (the last)
// "pscreep <command>: error: ..." naming the parameter or file, and leave the output directory
// it was pointed at byte for byte as it was (no new files either).
// Every pscreep start costs about a second (loading deal.II, MPI start-up), so the default set
// runs one representative case of each class of bad input (about 30 runs; the parser's cases
// are also unit tests in tests/common/test_parameters.cc); the heavy test cli_bad_input_full
// (PSCREEP_FUZZ=full) runs every case.
#include "../../calibration/calibration_case.h"
#include "../../laws/eq7_rate_law.h"
#include "../../calibration/calibration_parameters.h"
#include "../../common/hdf5_checksum.h"
#include "../../common/hdf5_file.h"
#include "../../common/parameters.h"
#include "../analysis/synthetic_creep_runs.h"
#include "../calibration/eq7_stand_in.h"
#include "../cli_helpers.h"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

namespace fs = std::filesystem;
using pscreep_test::run_pscreep;
using pscreep_test::slurp;
using pscreep_test::snapshot;

namespace
{
  struct Case
  {
    std::string command;   // "chain", ...
    std::string args;      // everything after the command, except --output
    std::string expected;  // must appear in the error line (parameter or file name)
  };

  const std::string protected_dir = "fuzz_protected";
  const std::string checksum_mismatch = "is corrupt: its content checksum does not match";

  bool full_sweep()
  {
    const char *v = std::getenv("PSCREEP_FUZZ");
    return v && std::string(v) == "full";
  }

  // All of `v` in the full sweep, else its entries at `chosen` (the representatives of the
  // default set).
  template <class T>
  std::vector<T> pick(const std::vector<T> &v, const std::vector<std::size_t> &chosen)
  {
    if (full_sweep()) return v;
    std::vector<T> s;
    for (const std::size_t k : chosen) s.push_back(v.at(k));
    return s;
  }

  // An earlier "good" run directory that no rejected run may touch.
  void make_protected_directory()
  {
    fs::remove_all(protected_dir);
    fs::create_directories(protected_dir + "/cases");
    for (const char *f : {"parameters.prm", "summary.json", "results.h5", "calibrated_law.json", "checkpoint.h5",
                          "prepared_pack.h5", "cases/gg.h5"})
      std::ofstream(protected_dir + "/" + f) << "earlier good " << f << "\n";
  }

  std::string write(const std::string &name, const std::string &text)
  {
    std::ofstream(name, std::ios::binary) << text;
    return name;
  }

  std::string example_text(const std::string &name) { return slurp(pscreep_test::example(name)); }

  // Checks one case; returns false (with a message) on any failure.
  void check(const Case &c, const std::string &output = protected_dir)
  {
    const auto before = snapshot(output);
    const auto r = run_pscreep(c.command + " --output " + output + " " + c.args, "timeout -s KILL 60 ", "fuzz");
    const std::string what = c.command + " " + c.args;
    EXPECT_EQ(r.status, 2) << what << "\n" << r.err;
    // It ends with one error line (progress lines of the run may come before it).
    ASSERT_GT(r.err.size(), 1u) << what << ": no message";
    const std::size_t last = r.err.rfind('\n', r.err.size() - 2);
    const std::string tail = r.err.substr(last == std::string::npos ? 0 : last + 1);
    EXPECT_EQ(tail.rfind("pscreep " + c.command + ": error: ", 0), 0u) << what << "\n" << r.err;
    EXPECT_EQ(r.err.back(), '\n') << what;
    std::size_t errors = 0;
    for (std::size_t at = r.err.find(": error: "); at != std::string::npos; at = r.err.find(": error: ", at + 1))
      ++errors;
    EXPECT_EQ(errors, 1u) << what << "\n" << r.err;
    EXPECT_NE(tail.find(c.expected), std::string::npos) << what << "\nexpected '" << c.expected << "' in: " << r.err;
    EXPECT_EQ(r.err.find("Stacktrace"), std::string::npos) << what;
    EXPECT_TRUE(snapshot(output) == before) << what << ": the output directory changed";
  }

  const std::vector<std::pair<std::string, std::string>> command_examples = {
    {"chain", "chain_oedometric.prm"},
    {"contact", "contact_evolution_873K_fast.prm"},
    {"aggregate", "pack_240.prm"},
    {"calibrate", "calibration_quartz.prm"}};

  // The Double (and list-of-Double) parameters of a command, from its --help.
  std::vector<std::string> double_parameters(const std::string &command)
  {
    const auto r = run_pscreep(command + " --help", "", "fuzz_help");
    std::vector<std::string> names;
    std::istringstream in(r.out);
    std::string line, name;
    while (std::getline(in, line))
      {
        if (line.size() > 2 && line[0] == ' ' && line[1] == ' ' && line[2] != ' ')
          name = line.substr(2, line.find(" = ") - 2);
        else if (line.find("allowed: [Double") != std::string::npos ||
                 line.find("allowed: [List of <[Double") != std::string::npos)
          names.push_back(name);
      }
    return names;
  }

  std::string leaf(const std::string &path) { return path.substr(path.rfind('/') + 1); }

  // "A/B/Name = value" as .prm text.
  std::string prm_entry(const std::string &path, const std::string &value)
  {
    std::vector<std::string> parts;
    std::istringstream in(path);
    for (std::string p; std::getline(in, p, '/');) parts.push_back(p);
    std::string text, end;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) text += "subsection " + parts[i] + "\n", end += "end\n";
    return text + "set " + parts.back() + " = " + value + "\n" + end;
  }
}  // namespace

class BadInput : public ::testing::Test
{
protected:
  void SetUp() override { make_protected_directory(); }
};

// Values that are not finite numbers of normal size, for every Double parameter of every
// command: NaN, infinities, overflow, underflow and subnormals (each parameter gets one of
// them in turn, alternately by --set and in the file). Default set: a subnormal by --set in
// the chain (the in-file path: parser unit tests).
TEST_F(BadInput, NonFiniteAndSubnormalValuesOfEveryParameter)
{
  const std::vector<std::string> bad = {"4e-320", "nan", "1e-400", "inf", "-inf", "1e400", "-1e-310", "0x1p-1074"};
  std::size_t k = 0;
  for (const auto &[command, example] : command_examples)
    {
      if (!full_sweep() && command != "chain") continue;
      const auto names = double_parameters(command);
      ASSERT_GT(names.size(), 5u) << command;
      for (const std::string &name : pick(names, {names.size() / 2}))
        {
          const std::string value = bad[k % bad.size()];
          if (k++ % 2 == 0)
            check({command, pscreep_test::example(example) + " --set '" + name + "=" + value + "'", name});
          else check({command, write("fuzz_value.prm", example_text(example) + prm_entry(name, value)), leaf(name)});
        }
    }
}

TEST_F(BadInput, MutatedParameterFiles)
{
  for (const auto &[command, example] : command_examples)
    {
      const std::string base = example_text(example);
      const std::vector<std::pair<std::string, std::string>> files = {
        {base + "set Nonsense key = 1\n", "Nonsense key"},
        {base + "subsection Nonsense section\nend\n", "Nonsense section"},
        {base + "subsection Conditions\n", "fuzz_file.prm"},                  // not closed
        {base + "end\n", "fuzz_file.prm"},                                    // one end too many
        {base + "subsection Rate law\n  set Alpha\nend\n", "fuzz_file.prm"},  // no '='
        {base + std::string("set Seed = \x01\x02\xff\xfe\n", 17), "fuzz_file.prm"},
        {std::string("\x7f"
                     "ELF\x02\x01\x01\0\0\0garbage",
                     17),
         "fuzz_file.prm"},
        {"", "fuzz_file.prm"},  // empty
        {"# only a comment\n\n", "fuzz_file.prm"},
        {"\xEF\xBB\xBF" + base + "set Nonsense key = 1\r\n", "Nonsense key"},  // BOM and CRLF still parse
      };
      // Default set: in the chain, a broken subsection, binary garbage, and BOM + CRLF with an
      // unknown key (unknown names, missing '=', control bytes, empty files: parser unit tests).
      if (!full_sweep() && command != "chain") continue;
      for (const auto &[text, expected] : pick(files, {2, 6, 9}))
        check({command, write("fuzz_file.prm", text), expected});
    }
}

// A file that includes itself or a file that includes it back used to overflow the stack.
TEST_F(BadInput, IncludeCyclesDirectoriesAndMissingFiles)
{
  write("fuzz_self.prm", "include fuzz_self.prm\n");
  write("fuzz_a.prm", "include fuzz_b.prm\n");
  write("fuzz_b.prm", "include fuzz_a.prm\n");
  fs::create_directories("fuzz_dir");
  write("fuzz_includes_dir.prm", "include fuzz_dir\n");
  write("fuzz_includes_missing.prm", "include fuzz_no_such_file.prm\n");
  for (const auto &[command, example] : command_examples)
    {
      if (command != "chain" && !full_sweep()) continue;  // default set: the chain's self-include
      check({command, "fuzz_self.prm", "fuzz_self.prm"});
      if (!full_sweep()) continue;
      check({command, "fuzz_a.prm", "fuzz_a.prm"});
      check({command, "fuzz_includes_dir.prm", "fuzz_dir"});
      check({command, "fuzz_includes_missing.prm", "fuzz_no_such_file.prm"});
      check({command, "fuzz_dir", "fuzz_dir"});
      check({command, "fuzz_no_such_input.prm", "fuzz_no_such_input.prm"});
    }
}

TEST_F(BadInput, SetMisuseAndCommandLine)
{
  const std::string chain = pscreep_test::example("chain_oedometric.prm");
  const std::vector<Case> cases = {
    {"chain", chain + " --set 'Chain/Number of grains'", "Chain/Number of grains"},
    {"chain", chain + " --set '=5'", "=5"},
    {"chain", chain + " --set 'Chain/=5'", "Chain/=5"},
    {"chain", chain + " --set 'Nowhere/Grain radius=1e-5'", "Nowhere/Grain radius"},
    {"chain", chain + " --set 'Grain radius=1e-5'", "Grain radius"},
    {"chain", chain + " --set 'Chain/Grain radius=big'", "Chain/Grain radius"},
    {"chain", chain + " --set 'Chain/Grain radius=1e-5 1e-5'", "Chain/Grain radius"},
    {"chain", chain + " --set \"$(printf 'Chain/Loading mode=\\001\\377')\"", "--set"},
    {"chain", chain + " --set", "--set"},
    {"chain", chain + " --frobnicate", "--frobnicate"},
    {"chain", chain + " " + chain, "more than one input file"},
    {"chain", chain + " --resume " + protected_dir, "--resume"},
    {"chain", chain + " --output ''", "--output"},
    {"contact", "--resume fuzz_no_such_dir", "fuzz_no_such_dir"},
    {"aggregate", "--resume " + protected_dir + " --set 'Aggregate/Task=prepare'", protected_dir + "/parameters.prm"},
  };
  // Default set: control bytes, an unknown option, an empty --output (a non-number: parser
  // unit tests).
  for (const Case &c : pick(cases, {7, 9, 12})) check(c);
}

// Under an address-space limit too small for OpenBLAS's buffer every command used to hang at
// start-up (OpenBLAS retries the allocation without end): now one line and exit status 4.
TEST(CommandLine, TooSmallAddressSpaceEndsWithAMessage)
{
  const auto r = run_pscreep("--version", "ulimit -v 600000; timeout -s KILL 60 ", "small_limit");
  EXPECT_EQ(r.status, 4) << r.err;
  EXPECT_NE(r.err.find("ulimit -v"), std::string::npos) << r.err;
}

TEST(CommandLine, VersionHelpAndNoCommand)
{
  const auto version = run_pscreep("--version", "", "version");
  EXPECT_EQ(version.status, 0);
  EXPECT_EQ(version.out.rfind("pscreep ", 0), 0u) << version.out;
  // Then the libraries it runs on, one indented line each.
  EXPECT_NE(version.out.find("\n  deal.II 9."), std::string::npos) << version.out;
  EXPECT_NE(version.out.find("\n  BLAS: "), std::string::npos) << version.out;
  EXPECT_NE(version.out.find("\n  MPI: "), std::string::npos) << version.out;
  const auto help = run_pscreep("--help", "", "version");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("commands:"), std::string::npos);
  const auto nothing = run_pscreep("", "", "version");
  EXPECT_EQ(nothing.status, 2);  // usage on stderr: a call without a command is a mistake
  EXPECT_NE(nothing.err.find("usage:"), std::string::npos);
}

// Values inside the declared patterns but outside physics, lists with empty items, and the
// checks that used to run after parameters.prm (or the law) had been written.
TEST_F(BadInput, NonsenseValuesAndLateChecksWriteNothing)
{
  const std::string chain = pscreep_test::example("chain_oedometric.prm");
  const std::string contact = pscreep_test::example("contact_evolution_873K_fast.prm");
  const std::string aggregate = pscreep_test::example("pack_240.prm");
  const std::string calibrate = pscreep_test::example("calibration_quartz.prm");
  std::string strains = "0.001";
  for (int i = 1; i < 9000; ++i) strains += ", 0.001";
  const std::vector<Case> cases = {
    {"chain", chain + " --set 'Conditions/Pressure=1e300'", "Conditions/Pressure"},
    {"chain", chain + " --set 'Conditions/Temperature=1e300'", "Conditions/Temperature"},
    {"chain", chain + " --set 'Conditions/Temperature=1e-300'", "Conditions/Temperature"},
    {"chain", chain + " --set 'Conditions/Film retardation f_r=1e300'", "Film retardation f_r"},
    {"chain", chain + " --set 'Time stepping/Report strains=0.1,,0.2'", "Report strains"},
    {"chain", chain + " --set 'Time stepping/Report strains=0.1, 0.2,'", "Report strains"},
    {"chain", chain + " --set 'Time stepping/Final time=0'", "Final time"},
    {"chain", chain + " --set 'Time stepping/Report strains=" + strains + "'", "Report strains"},
    {"contact", contact + " --set 'Evolution/Normal force=1e6'", "Normal force"},
    {"contact", contact + " --set 'Evolution/Temperature=1e300'", "Evolution/Temperature"},
    {"contact", contact + " --set 'Output/Profile Delta u=0.01,,0.03'", "Profile Delta u"},
    {"contact", contact + " --set 'Output/Profile times=100, 100'", "Profile times"},
    {"contact", contact + " --set 'Mode=elastic' --set 'Elastic/Loads=1e6'", "Elastic/Loads"},
    {"aggregate", aggregate + " --set 'Compaction/Pressures=0, 40e6,'", "Compaction/Pressures"},
    {"aggregate", aggregate + " --set 'Creep/Temperature=1e-300'", "Creep/Temperature"},
    {"aggregate", aggregate + " --set 'Creep/Confining pressure=1e300'", "Creep/Confining pressure"},
    {"calibrate", calibrate + " --set 'Calibration/Film retardations=1, 1'", "Film retardations"},
    {"calibrate", calibrate + " --set 'Calibration/Temperatures=1e-300'", "Temperatures"},
    {"calibrate",
     calibrate + " --set 'Calibration/Initial flat fractions=' --set 'Calibration/Grain radii=40e-6'"
                 " --set 'Calibration/Initial flat radii=30e-6'",
     "Initial flat radius"},
    {"calibrate", calibrate + " --set 'Calibration/Initial flat radii=1e-6'", "Initial flat fractions"},  // both lists
    {"calibrate", calibrate + " --set 'Calibration/Contact families=grain-grain, grain-grain'", "Contact families"},
    {"calibrate", calibrate + " --set 'Calibration/Fit flat fraction=true'", "Fit flat fraction"},  // with the cap
    {"aggregate", aggregate + " --set 'Compaction/Pressures=0, 3e9'", "Compaction/Pressures"},
    {"aggregate", aggregate + " --set 'Preparation/Maximum pressure=1e308'", "Preparation/Maximum pressure"},
    {"calibrate", calibrate + " --set 'Calibration/Grain radii=0.2'", "Grain radii"},
    {"calibrate", calibrate + " --set 'Calibration/Contact families=grain-grain,'", "Contact families"},
  };
  // Default set: NaN results, the HDF5 attribute limit, a late check of the contact, an
  // aggregate temperature outside physics, and calibrate's late HDF5 error (empty list items:
  // parser unit tests).
  for (const Case &c : pick(cases, {0, 7, 8, 11, 14, 16, 22, 23, 24, 25})) check(c);
}

// Files read back that are not regular files (a FIFO would hang the reader, /dev/zero would
// be read without end) are refused before they are opened.
TEST_F(BadInput, FilesThatAreNotRegularFiles)
{
  fs::remove("fuzz_fifo.h5");
  ASSERT_EQ(mkfifo("fuzz_fifo.h5", 0600), 0);
  const std::string aggregate = pscreep_test::example("pack_240.prm");
  const std::string creep = aggregate + " --set 'Aggregate/Task=creep'";
  const std::vector<Case> cases = {
    {"aggregate", aggregate + " --set 'Pack/Prepared pack file=fuzz_fifo.h5'", "not a regular file"},
    {"aggregate", creep + " --set 'Rate law/Coefficients file=/dev/zero'", "not a regular file"},
    {"aggregate", creep + " --set 'Rate law/Coefficients file=fuzz_fifo.h5'", "not a regular file"},
    {"contact", "fuzz_fifo.h5", "not a regular file"},
  };
  for (const Case &c : cases) check(c);
  fs::remove("fuzz_fifo.h5");
}

// A run into a directory whose lock another process holds (a run still writing there) fails
// at once with exit status 2 and leaves the directory as it was; once the lock is free it runs.
TEST_F(BadInput, DirectoryLockedByAnotherRun)
{
  fs::remove_all("fuzz_locked");
  fs::create_directories("fuzz_locked");
  const int fd = ::open("fuzz_locked/.pscreep-lock", O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  check({"contact", pscreep_test::example("contact_elastic_hertz.prm"), "another pscreep run is writing"},
        "fuzz_locked");
  ::close(fd);
  EXPECT_EQ(
    run_pscreep("contact " + pscreep_test::example("contact_elastic_hertz.prm") + " --output fuzz_locked", "", "fuzz")
      .status,
    0);
}

// The study: entries its matrix owns, duplicated or unphysical matrix lists, an empty list, a
// setting that one run's command refuses, and the analysis settings; each is found before the
// study directory or any run directory is written.
TEST_F(BadInput, StudyMatrixRunsAndAnalysis)
{
  const std::string study = pscreep_test::example("study_small.prm");
  const std::vector<Case> cases = {
    {"study", study + " --set 'Creep/Temperature=900'", "Creep/Temperature"},
    {"study", study + " --set 'Study/Temperatures=823, 823'", "Study/Temperatures"},
    {"study", study + " --set 'Study/Pressures=1e300'", "Study/Pressures"},
    {"study", study + " --set 'Study/Geometries='", "Study/Geometries"},
    {"study", study + " --set 'Time stepping/Final time=0'", "Time stepping/Final time"},
    {"study", study + " --set 'Analysis/Strain levels=0.01, 2'", "Analysis/Strain levels"},
    {"study", study + " --set 'Study/Geometries=3d,'", "Study/Geometries"},
    {"study", study + " --set 'Study/Geometries=3d, 3d'", "Study/Geometries"},
  };
  for (const Case &c : cases) check(c);
}

// The study file itself: an unknown entry, a geometry that is not one, a missing law file, a
// missing input file (default set: the first two).
TEST_F(BadInput, StudyFileAndSetMisuse)
{
  const std::string study = pscreep_test::example("study_small.prm");
  const std::vector<Case> cases = {
    {"study", write("fuzz_study.prm", example_text("study_small.prm") + "subsection Study\n  set Nonsense = 1\nend\n"),
     "Nonsense"},
    {"study", study + " --set 'Study/Geometries=4d'", "Study/Geometries"},
    {"study", study + " --set 'Rate law/Coefficients file=fuzz_no_such_law.json'", "fuzz_no_such_law.json"},
    {"study", "fuzz_no_such_study.prm", "fuzz_no_such_study.prm"},
    {"study", study + " --set 'Study/Reference pressure=-1'", "Study/Reference pressure"},
  };
  for (const Case &c : pick(cases, {0, 1})) check(c);
}

// `pscreep analyze DIR`: its settings (defaults and --set: it reads no parameter file), a
// missing, empty or not-a-directory DIR, and run directories whose results.h5 is corrupt or
// missing. Each is an error before the output directory is touched.
TEST_F(BadInput, AnalyzeSettingsAndRunDirectories)
{
  fs::remove_all("fuzz_analyze");
  synthetic::Run run;
  synthetic::sample(
    run, [](double s) { return 0.01 * std::pow(s, 0.35); }, 1e-3, 1e-2, 0.05);
  synthetic::write_run("fuzz_analyze/good/runs/run_0", run);
  fs::create_directories("fuzz_analyze/empty");
  synthetic::write_run("fuzz_analyze/corrupt/runs/run_0", run);
  write("fuzz_analyze/corrupt/runs/run_0/results.h5", "garbage, not HDF5");
  synthetic::write_run("fuzz_analyze/missing/runs/run_0", run);
  fs::remove("fuzz_analyze/missing/runs/run_0/results.h5");
  const std::string good = "fuzz_analyze/good";
  const std::vector<Case> cases = {
    {"analyze", good + " --set 'Analysis/Strain levels=0.01,,0.02'", "Analysis/Strain levels"},
    {"analyze", "fuzz_analyze/corrupt", "results.h5"},
    {"analyze", good + " --set 'Analysis/Nonsense=1'", "Analysis/Nonsense"},
    {"analyze", "fuzz_analyze/no_such_study", "fuzz_analyze/no_such_study"},
    {"analyze", good + " --set 'Analysis/Smoothing half-width=nan'", "Analysis/Smoothing half-width"},
    {"analyze", good + " --set 'Analysis/Early window strains=0.01'", "Analysis/Early window strains"},
    {"analyze", good + " --set 'Analysis/Strain levels=0.01, 2'", "Analysis/Strain levels"},
    {"analyze", good + " --set 'Analysis/Figures=maybe'", "Figures"},
    {"analyze", good + " --set 'Analysis/Smoothing minimum points=1'", "Smoothing minimum points"},
    {"analyze", "fuzz_analyze/empty", "fuzz_analyze/empty"},
    {"analyze", "fuzz_analyze/missing", "results.h5"},
    {"analyze", pscreep_test::example("study_small.prm"), "study_small.prm"},
  };
  // Default set: an empty list item, a corrupt results.h5, an unknown entry and a missing
  // directory.
  for (const Case &c : pick(cases, {0, 1, 2, 3})) check(c);
}

// Counts that set the work of a loop, at the largest int, and sizes beyond the machine: each
// fails at once (the sizes with the memory they would need).
TEST_F(BadInput, HugeCountsAndSizesFailAtOnce)
{
  const std::string aggregate = pscreep_test::example("pack_240.prm");
  const std::string big = "2147483647";
  const std::vector<Case> cases = {
    {"aggregate", aggregate + " --set 'Preparation/Pressure increments=" + big + "'", "Pressure increments"},
    {"aggregate", aggregate + " --set 'Preparation/Number of cycles=" + big + "'", "Number of cycles"},
    {"aggregate", aggregate + " --set 'Creep/Loading increments=" + big + "'", "Loading increments"},
    {"aggregate", aggregate + " --set 'Pack/Maximum placement attempts=" + big + "'", "Maximum placement attempts"},
    {"aggregate", aggregate + " --set 'Pack/Initial porosity=0.3'", "Initial porosity"},
    {"aggregate", aggregate + " --set 'Preparation/Jamming strain increment=1e-12'", "Jamming strain increment"},
    {"aggregate", aggregate + " --set 'Pack/Number of spheres=1000000000'", "GB"},
    {"chain", pscreep_test::example("chain_oedometric.prm") + " --set 'Chain/Number of grains=1000000000'", "GB"},
    {"calibrate", pscreep_test::example("calibration_quartz.prm") + " --set 'Calibration/Samples per case=1000000000'",
     "Samples per case"},
    {"contact",
     pscreep_test::example("contact_evolution_873K_fast.prm") + " --set 'Mesh/Elements per contact radius=1e6'",
     "GB of memory, more than the"},
    {"calibrate", pscreep_test::example("calibration_quartz.prm") + " --set 'Mesh/Elements per contact radius=1e6'",
     "Mesh/Elements per contact radius"},
  };
  // Default set: a count at the largest int, the calibration's sample count, the FEM mesh, and
  // (below) the sphere count, into a new directory.
  for (const Case &c : pick(cases, {0, 8, 9})) check(c);
  fs::remove_all("fuzz_new");
  check({"aggregate", aggregate + " --set 'Pack/Number of spheres=1000000000'", "GB"}, "fuzz_new");
  const std::string err = slurp("fuzz_stderr.txt");
  EXPECT_NE(err.find("Number of spheres"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists("fuzz_new")) << "a rejected run leaves no new directory";
}

// Corrupted law files (a chain run reads the law).
TEST_F(BadInput, CorruptedLawFiles)
{
  const std::string chain = pscreep_test::example("chain_oedometric.prm");
  const std::string head = R"({"format": "pscreep calibrated eq. 7 law", "format_version": 1, )";
  const std::vector<std::string> laws = {
    "not json at all",
    "",
    R"({"coefficients": {"alpha": 1.1, "beta": 0.1}})",  // no format
    R"({"format": "something else", "format_version": 1, "coefficients": {"alpha": 1.1, "beta": 0.1}})",
    R"({"format": "pscreep calibrated eq. 7 law", "format_version": 2, "coefficients": {"alpha": 1.1, "beta": 0.1}})",
    head + R"("coefficients": {"alpha": -1.1, "beta": 0.1}})",
    head + R"("coefficients": {"alpha": "x", "beta": 0.1}})",
    head + R"("coefficients": {"alpha": 1e999, "beta": 0.1}})",
    head + R"("coefficients": {"alpha": 1.1, "beta": 0.1}, "validity": {"temperature": [873, 773],
       "film_retardation": [0.001, 1], "grain_radius": [2e-5, 8e-5], "contact_radius": [1e-6, 3e-5],
       "mean_stress": [1e7, 5e9]}})",
    head + R"("coefficients": {"alpha": 1.1, "beta": 0.1}, "validity": {"temperature": [773]}})",
    std::string("{\"format\": \"\xff\xfe\x01\"}"),
  };
  for (std::size_t k = 0; k < laws.size(); ++k)
    {
      if (!full_sweep() && k != 4 && k != 8) continue;  // default set: a wrong version, inverted ranges
      const std::string file = write("fuzz_law_" + std::to_string(k) + ".json", laws[k]);
      check({"chain", chain + " --set 'Rate law/Coefficients file=" + file + "'", file});
    }
}

// HDF5 files read back: a prepared pack, checkpoints of contact and aggregate runs, and the
// cached cases of a calibration, each damaged in the ways a disk or a user damages files.
class CorruptedFiles : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    const std::string aggregate = pscreep_test::example("pack_240.prm");
    fs::remove_all("fuzz_pack");
    ASSERT_EQ(
      run_pscreep(
        "aggregate " + aggregate +
          " --output fuzz_pack --set 'Pack/Number of spheres=30'"
          " --set 'Preparation/Number of cycles=1' --set 'Compaction/Pressures=0' --set 'Output/Write VTP=false'",
        "", "fuzz_setup")
        .status,
      0);
    fs::remove_all("fuzz_creep");
    ASSERT_EQ(run_pscreep(
                "aggregate " + aggregate +
                  " --output fuzz_creep --set 'Aggregate/Task=creep'"
                  " --set 'Pack/Prepared pack file=fuzz_pack/prepared_pack.h5' --set 'Creep/Maximum number of steps=4'"
                  " --set 'Creep/Checkpoint interval=2' --set 'Output/Write VTP=false'",
                "", "fuzz_setup")
                .status,
              0);
    fs::remove_all("fuzz_contact");
    ASSERT_EQ(
      run_pscreep(
        "contact " + pscreep_test::example("contact_evolution_873K_fast.prm") +
          " --output fuzz_contact --set 'Time stepping/Maximum number of steps=3' --set 'Output/Write VTU=false'"
          " --set 'Output/Profile Delta u=0'",
        "", "fuzz_setup")
        .status,
      0);
    make_calibration_directory("fuzz_calibration");
  }

  // A calibration directory as `pscreep calibrate` leaves it, with the eq. 7 stand-in as "FEM".
  static void make_calibration_directory(const std::string &dir)
  {
    using namespace pscreep;
    using namespace pscreep::laws;
    using namespace pscreep::calibration;
    fs::remove_all(dir);
    fs::create_directories(dir + "/cases");
    const std::string prm_text =
      "subsection Calibration\n  set Contact families = grain-grain\n  set Temperatures = 873\n"
      "  set Film retardations = 1\nend\nsubsection Report\n  set Convergence levels = 0.01\nend\n";
    write(dir + "/parameters.prm", prm_text);
    CalibrationInput in;
    dealii::ParameterHandler prm;
    in.add_parameters(prm);
    read_parameters(prm, dir + "/parameters.prm", {});
    const CalibrationParameters s = in.settings();
    for (const CalibrationCase &c : s.cases)
      {
        const std::string file = dir + "/cases/" + c.id() + ".h5";
        {
          HDF5File h5(file, HDF5File::Mode::create);
          h5.write_attribute("/", "fem_key", "stand-in");
          h5.write_attribute("/", "case", c.id());
          pscreep_test::eq7_stand_in(c, Material(), Eq7RateLaw(1.4, 0.09), 0.02, 1e-8).write(h5, "/series");
        }
        add_hdf5_content_checksum(file);
      }
    write(dir + "/calibrated_law.json", R"({"format": "pscreep calibrated eq. 7 law", "format_version": 1,
      "coefficients": {"alpha": 1.4, "beta": 0.09}})");
  }

  enum Damage
  {
    truncated,
    signature,
    flipped_value
  };

  // Damaged copies of `file`: truncated, the signature broken, one bit flipped in a value of
  // each of `datasets` (a flip in unused bytes of the file would change nothing), empty, garbage.
  // The default set takes only the `representative` one (a flip: in the first dataset).
  static std::vector<std::string> damaged(const std::string &file, const std::vector<std::string> &datasets,
                                          Damage representative = flipped_value)
  {
    const std::string good = slurp(file);
    std::vector<std::string> v = {good.substr(0, good.size() / 2), good};
    v[1][2] ^= 0x10;
    for (const std::string &d : datasets)
      {
        std::vector<double> values;
        {
          const pscreep::HDF5File h5(file, pscreep::HDF5File::Mode::read_only);
          values = h5.read(d);
        }
        const auto x = std::find_if(values.rbegin(), values.rend(), [](double y) { return y != std::round(y); });
        EXPECT_NE(x, values.rend()) << d;
        if (x == values.rend()) continue;
        const std::size_t at = good.find(std::string(reinterpret_cast<const char *>(&*x), sizeof(double)));
        EXPECT_NE(at, std::string::npos) << d;
        if (at == std::string::npos) continue;
        v.push_back(good);
        v.back()[at + 3] ^= 0x10;
      }
    if (!full_sweep()) return {v.at(representative)};
    v.push_back(good.substr(0, 100));
    v.push_back("");
    v.push_back("garbage, not HDF5");
    return v;
  }
};

TEST_F(CorruptedFiles, PreparedPack)
{
  make_protected_directory();
  const std::string args =
    pscreep_test::example("pack_240.prm") + " --set 'Pack/Prepared pack file=fuzz_copy/prepared_pack.h5'";
  for (const std::string &bytes : damaged("fuzz_pack/prepared_pack.h5", {"/pack/radius", "/pack/position"}))
    {
      fs::create_directories("fuzz_copy");
      write("fuzz_copy/prepared_pack.h5", bytes);
      check({"aggregate", args, "fuzz_copy/prepared_pack.h5"});
    }
  // A valid HDF5 file that is not a prepared pack.
  if (full_sweep())
    check({"aggregate", pscreep_test::example("pack_240.prm") + " --set 'Pack/Prepared pack file=fuzz_pack/results.h5'",
           "fuzz_pack/results.h5"});
}

TEST_F(CorruptedFiles, Checkpoints)
{
  ASSERT_TRUE(fs::exists("fuzz_creep/checkpoint.h5"));
  ASSERT_TRUE(fs::exists("fuzz_contact/checkpoint.h5"));
  for (const std::string &bytes : damaged("fuzz_creep/checkpoint.h5", {"/time_series/time", "/pack/position"}))
    {
      fs::remove_all("fuzz_copy");
      fs::copy("fuzz_creep", "fuzz_copy", fs::copy_options::recursive);
      fs::remove("fuzz_copy/summary.json");  // as if killed: a finished run is not resumed
      write("fuzz_copy/checkpoint.h5", bytes);
      check({"aggregate", "--resume fuzz_copy", full_sweep() ? "checkpoint" : checksum_mismatch}, "fuzz_copy");
    }
  for (const std::string &bytes :
       damaged("fuzz_contact/checkpoint.h5", {"/state/scalars", "/time_series/delta_u"}, truncated))
    {
      fs::remove_all("fuzz_copy");
      fs::copy("fuzz_contact", "fuzz_copy", fs::copy_options::recursive);
      fs::remove("fuzz_copy/summary.json");
      write("fuzz_copy/checkpoint.h5", bytes);
      check({"contact", "--resume fuzz_copy", "checkpoint"}, "fuzz_copy");
    }
  // The undamaged checkpoints resume (the cases above fail for the damage, not for the set-up;
  // in the default set the flip's checksum error shows that).
  if (!full_sweep()) return;
  fs::remove_all("fuzz_copy");
  fs::copy("fuzz_creep", "fuzz_copy", fs::copy_options::recursive);
  EXPECT_EQ(run_pscreep("aggregate --resume fuzz_copy --set 'Creep/Maximum number of steps=6'", "", "fuzz").status, 0);
}

namespace
{
  // Sets entry `k` of a double dataset of `file` to `value` and gives the file a valid checksum
  // again: a forged file that only the field checks can refuse.
  void forge(const std::string &file, const std::string &dataset, std::size_t k, double value)
  {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0) << file;
    const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
    ASSERT_GE(d, 0) << dataset;
    const hid_t space = H5Dget_space(d);
    std::vector<double> v(H5Sget_simple_extent_npoints(space));
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    ASSERT_LT(k, v.size()) << dataset;
    v[k] = value;
    H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Sclose(space);
    H5Dclose(d);
    if (H5Aexists(f, "content_checksum") > 0) H5Adelete(f, "content_checksum");
    H5Fclose(f);
    pscreep::add_hdf5_content_checksum(file);
  }
}  // namespace

// Forged files (valid checksums): every state field is checked for finiteness and range.
TEST_F(CorruptedFiles, ForgedStateFields)
{
  struct Forgery
  {
    std::string run, command, dataset;
    std::size_t entry;
    double value;
    std::string expected = "";  // in the message; empty: the dataset
  };
  const double nan = std::nan("");
  const std::vector<Forgery> forgeries = {
    {"fuzz_creep", "aggregate", "/integrator/state", 0, -1e-9},
    {"fuzz_creep", "aggregate", "/integrator/state", 1, nan},
    {"fuzz_creep", "aggregate", "/time_series/strain", 1, nan},
    {"fuzz_creep", "aggregate", "/pack/memory/dissolved", 0, HUGE_VAL, "non-physical flat radius"},
    {"fuzz_contact", "contact", "/state/dissolved", 3, nan},
    {"fuzz_contact", "contact", "/time_series/delta_u", 1, HUGE_VAL},
  };
  for (const Forgery &f : pick(forgeries, {0, 2, 4}))
    {
      fs::remove_all("fuzz_copy");
      fs::copy(f.run, "fuzz_copy", fs::copy_options::recursive);
      fs::remove("fuzz_copy/summary.json");  // as if killed: a finished run is not resumed
      forge("fuzz_copy/checkpoint.h5", f.dataset, f.entry, f.value);
      check({f.command, "--resume fuzz_copy", f.expected.empty() ? f.dataset : f.expected}, "fuzz_copy");
    }
  // A prepared pack whose contact memory holds an infinite dissolution.
  fs::remove_all("fuzz_copy");
  fs::create_directories("fuzz_copy");
  fs::copy("fuzz_pack/prepared_pack.h5", "fuzz_copy/prepared_pack.h5");
  forge("fuzz_copy/prepared_pack.h5", "/pack/memory/dissolved", 0, HUGE_VAL);
  make_protected_directory();
  check({"aggregate",
         pscreep_test::example("pack_240.prm") + " --set 'Aggregate/Task=creep'" +
           " --set 'Pack/Prepared pack file=fuzz_copy/prepared_pack.h5'",
         "non-physical flat radius, distance or dissolution"});
}

TEST_F(CorruptedFiles, CalibrationCasesAndLaw)
{
  // The undamaged directory gives a report (the full sweep: a report with figures takes seconds;
  // in the default set the flip's checksum error shows that the set-up is not what fails).
  if (full_sweep())
    {
      const auto good = run_pscreep("report fuzz_calibration --output fuzz_report", "", "fuzz");
      ASSERT_EQ(good.status, 0) << good.err;
    }
  const std::string id = fs::directory_iterator("fuzz_calibration/cases")->path().filename().string();
  for (const std::string &bytes : damaged("fuzz_calibration/cases/" + id, {"/series/time", "/series/contact_radius"}))
    {
      fs::remove_all("fuzz_copy");
      fs::copy("fuzz_calibration", "fuzz_copy", fs::copy_options::recursive);
      write("fuzz_copy/cases/" + id, bytes);
      check({"report", "fuzz_copy", full_sweep() ? id : id + "' " + checksum_mismatch}, "fuzz_report");
    }
  if (!full_sweep()) return;  // the law file's checks: CorruptedLawFiles
  fs::remove_all("fuzz_copy");
  fs::copy("fuzz_calibration", "fuzz_copy", fs::copy_options::recursive);
  write("fuzz_copy/calibrated_law.json", R"({"format": "pscreep calibrated eq. 7 law", "format_version": 7})");
  check({"report", "fuzz_copy", "calibrated_law.json"}, "fuzz_report");
}

// One directory, one run (docs/outputs.md): a run into a directory that holds another run, or
// files no manifest names, is refused with nothing touched; --overwrite removes only the
// earlier run's files; a run that fails (solver, file-size limit) where a finished run was
// leaves that run byte for byte.
TEST(OutputDirectory, OneDirectoryOneRun)
{
  const std::string dir = "dir_rule";
  const std::string chain = "chain " + pscreep_test::example("chain_oedometric.prm");
  const std::string pack = "aggregate " + pscreep_test::example("pack_240.prm") +
                           " --set 'Pack/Number of spheres=30' --set 'Output/Write VTP=false'";
  fs::remove_all(dir);
  auto r = run_pscreep(pack + " --output " + dir, "", "dir_rule");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto finished = snapshot(dir);
  const auto refused = [&](const std::string &args, const std::string &expected) {
    const auto before = snapshot(dir);
    const auto f = run_pscreep(args + " --output " + dir, "timeout -s KILL 60 ", "dir_rule");
    EXPECT_EQ(f.status, 2) << args << "\n" << f.err;
    EXPECT_NE(f.err.find(expected), std::string::npos) << args << "\nexpected '" << expected << "' in " << f.err;
    EXPECT_TRUE(snapshot(dir) == before) << args << ": the directory changed";
  };
  refused(chain, "holds a finished run of 'pscreep aggregate'");
  refused(pack + " --set 'Pack/Seed=2'", "Pack/Seed = 1 there, 2 here");
  std::ofstream(dir + "/notes.txt") << "mine";
  refused(pack, "no pscreep manifest names ('notes.txt')");

  // --overwrite with a run that fails in the solver (exit 3): the finished run stays.
  r = run_pscreep(pack +
                    " --set 'Equilibrium/Maximum relaxation iterations=1' --set 'Equilibrium/Maximum iterations=1'"
                    " --overwrite --output " +
                    dir,
                  "", "dir_rule");
  EXPECT_EQ(r.status, 3) << r.err;
  fs::remove(dir + "/notes.txt");
  EXPECT_TRUE(snapshot(dir) == finished) << "a failed run changed the finished one";

  // The same run again, past a file-size limit (exit 4): the finished run stays.
  r = run_pscreep(pack + " --output " + dir, "ulimit -f 8; ", "dir_rule");
  EXPECT_EQ(r.status, 4) << r.err;
  EXPECT_NE(r.err.find("file-size limit"), std::string::npos) << r.err;
  EXPECT_TRUE(snapshot(dir) == finished) << "a run stopped by a full disk changed the finished one";

  // --overwrite: the pack run's files go, a user's file stays.
  std::ofstream(dir + "/notes.txt") << "mine";
  r = run_pscreep(chain + " --overwrite --output " + dir, "", "dir_rule");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/prepared_pack.h5"));
  EXPECT_TRUE(fs::exists(dir + "/results.h5"));
  EXPECT_EQ(slurp(dir + "/notes.txt"), "mine");
  EXPECT_EQ(nlohmann::json::parse(slurp(dir + "/summary.json"))["command"], "chain");
}
