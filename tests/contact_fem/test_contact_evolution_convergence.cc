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

  /// Runs the three settings (default first, finest last) and checks the study's criteria.
  void study(const char *what, const std::vector<std::pair<const char *, EvolutionParameters>> &settings)
  {
    std::vector<StudyRun> runs;
    for (const auto &[label, p] : settings)
      {
        runs.push_back(run(p));
        print(std::string(what) + ", " + label, runs.back());
        ASSERT_EQ(runs.back().result.stop_reason, "stop Delta u");
        for (const double t : runs.back().level_times) ASSERT_GT(t, 0.);
      }
    for (const StudyRun &r : runs) print_changes(what, r, runs.back());
    EXPECT_LT(max_relative_change(runs[runs.size() - 2], runs.back()), 0.01) << what << ": two finest settings";
    EXPECT_LT(max_relative_change(runs.front(), runs.back()), 0.02) << what << ": default against the finest";
  }

  void time_step_and_mesh_study(const char *label, const EvolutionParameters &p)
  {
    std::vector<std::pair<const char *, EvolutionParameters>> time_steps = {{"default", p}}, meshes = {{"default", p}};
    for (const double f : {2., 4.})
      {
        EvolutionParameters q = p;
        q.max_increment /= f;
        q.error_tolerance /= f;
        time_steps.emplace_back(f == 2. ? "tolerances / 2" : "tolerances / 4", q);
      }
    for (const double f : {1.5, 2.})
      {
        EvolutionParameters q = p;
        q.mesh.elements_per_contact_radius *= f;
        meshes.emplace_back(f == 1.5 ? "elements x 1.5" : "elements x 2", q);
      }
    study((std::string(label) + ", time step").c_str(), time_steps);
    study((std::string(label) + ", mesh").c_str(), meshes);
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
