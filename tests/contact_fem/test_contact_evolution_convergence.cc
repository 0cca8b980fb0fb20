// Part 2 convergence study (label heavy): three cases of the calibration matrix (grain-grain
// 873 K, f_r = 1 and 1e-3; grain-wall 823 K, f_r = 1e-3), full evolutions from a Hertz
// contact to Delta u = 0.1 R, refined in time step (Maximum increment and Error tolerance / 2 and / 4) and in mesh
// (elements per contact radius x 1.5 and x 2). The times to reach the four convergence levels
// of the calibration report (0.0025, 0.025, 0.05, 0.075 R) change by < 1 % between the two
// finest settings of each refinement, and the default setting is within 2 % of the finest.
#include "evolution_study.h"

#include <gtest/gtest.h>

#include <cstdio>

using namespace pscreep;
using namespace pscreep::contact_fem;
using namespace evolution_study;

namespace
{
  EvolutionParameters case_parameters(ContactFamily family, double temperature, double fr)
  {
    EvolutionParameters p;
    p.geometry.family = family;
    p.temperature = temperature;
    p.retardation_fr = fr;
    p.profile_delta_u = {};
    return p;
  }

  void print_changes(const char *label, const StudyRun &r, const StudyRun &finest)
  {
    std::printf("  %-30s t / t(finest) - 1 =", label);
    for (std::size_t k = 0; k < r.level_times.size(); ++k)
      std::printf(" %+.2e", r.level_times[k] / finest.level_times[k] - 1.);
    std::printf("\n");
  }

  /// Checks the study's criteria on three runs (default first, finest last).
  void check(const char *what, const std::vector<const StudyRun *> &runs)
  {
    for (const StudyRun *r : runs) print_changes(what, *r, *runs.back());
    EXPECT_LT(max_relative_change(*runs[1], *runs[2]), 0.01) << what << ": two finest settings";
    EXPECT_LT(max_relative_change(*runs[0], *runs[2]), 0.02) << what << ": default against the finest";
  }

  StudyRun run_setting(const std::string &label, const EvolutionParameters &p)
  {
    StudyRun r = run(p);
    print(label, r);
    std::fflush(stdout);
    EXPECT_EQ(r.result.stop_reason, "stop Delta u") << label;
    for (const double t : r.level_times) EXPECT_GT(t, 0.) << label;
    return r;
  }

  void time_step_and_mesh_study(const std::string &label, const EvolutionParameters &p)
  {
    const StudyRun base = run_setting(label + ", default", p);
    std::vector<StudyRun> time_steps, meshes;
    for (const double f : {2., 4.})
      {
        EvolutionParameters q = p;
        q.max_increment /= f;
        q.error_tolerance /= f;
        time_steps.push_back(run_setting(label + (f == 2. ? ", tolerances / 2" : ", tolerances / 4"), q));
      }
    for (const double f : {1.5, 2.})
      {
        EvolutionParameters q = p;
        q.mesh.elements_per_contact_radius *= f;
        meshes.push_back(run_setting(label + (f == 1.5 ? ", elements x 1.5" : ", elements x 2"), q));
      }
    check((label + ", time step").c_str(), {&base, &time_steps[0], &time_steps[1]});
    check((label + ", mesh").c_str(), {&base, &meshes[0], &meshes[1]});
  }
}  // namespace

TEST(ContactEvolutionConvergence, GrainGrainFastDiffusion)
{
  time_step_and_mesh_study("grain-grain 873 K f_r = 1", case_parameters(ContactFamily::grain_grain, 873., 1.));
}

TEST(ContactEvolutionConvergence, GrainGrainSlowDiffusion)
{
  time_step_and_mesh_study("grain-grain 873 K f_r = 1e-3", case_parameters(ContactFamily::grain_grain, 873., 1e-3));
}

TEST(ContactEvolutionConvergence, GrainWallSlowDiffusion)
{
  time_step_and_mesh_study("grain-wall 823 K f_r = 1e-3", case_parameters(ContactFamily::grain_wall, 823., 1e-3));
}
