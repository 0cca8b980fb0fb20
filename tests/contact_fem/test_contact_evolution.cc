// Part 2 evolution (fast variants): a short run from a Hertz contact; tightening the time
// step and the mesh changes Delta u at the end by < 1%; --resume from a checkpoint gives the
// same result as an uninterrupted run, bitwise, with rejected steps before the checkpoint (also
// with the mesh that follows the dissolved surface, whose checkpoints resume only with that
// setting); a large flat stops at the stop contact radius without re-meshing at every step;
// bad input is refused.
#include "../../contact_fem/contact_evolution.h"
#include "../../common/input_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

using namespace pscreep;
using namespace pscreep::contact_fem;

namespace
{
  EvolutionParameters short_run(double fr)
  {
    EvolutionParameters p;
    p.retardation_fr = fr;
    p.stop_delta_u = 0.005;
    p.profile_delta_u = {0., 0.005};
    return p;
  }

  void print(const char *label, const EvolutionResult &r)
  {
    const EvolutionSeries &s = r.series;
    std::printf("%-28s steps %4u (rejected %3u, remeshes %u)  t = %.5e s  Delta u = %.6e m  a = %.4e -> %.4e m  "
                "FEM/eq7 %.4f -> %.4f  %.2f s\n",
                label, r.steps, r.rejected_steps, r.remeshes, s.time.back(), s.delta_u.back(), s.contact_radius.front(),
                s.contact_radius.back(), s.rate_ratio.front(), s.rate_ratio.back(), r.wall_seconds);
  }

  /// Delta u at time t, linear between steps.
  double delta_u_at(const EvolutionSeries &s, double t)
  {
    for (std::size_t i = 1; i < s.size(); ++i)
      if (s.time[i] >= t)
        return s.delta_u[i - 1] + (s.delta_u[i] - s.delta_u[i - 1]) * (t - s.time[i - 1]) / (s.time[i] - s.time[i - 1]);
    return s.delta_u.back();
  }
}  // namespace

TEST(ContactEvolution, ShortRunConvergesInTimeStepAndMesh)
{
  for (const double fr : {1., 1e-3})
    {
      EvolutionParameters p = short_run(fr);
      const EvolutionResult ref = run_contact_evolution(p);
      print(fr == 1. ? "f_r = 1, default" : "f_r = 1e-3, default", ref);
      const EvolutionSeries &s = ref.series;
      EXPECT_EQ(ref.stop_reason, "stop Delta u");
      EXPECT_GE(s.delta_u.back(), 0.005 * 40e-6);
      // The contact grows and the mean stress falls; the elastic approach and the dissolved
      // thickness both contribute to the convergence of the centres.
      EXPECT_GT(s.contact_radius.back(), s.contact_radius.front());
      EXPECT_LT(s.mean_stress.back(), s.mean_stress.front());
      EXPECT_NEAR(s.convergence.back(), s.delta_u.back() + s.elastic_approach.back() - s.elastic_approach.front(),
                  1e-18);
      for (std::size_t i = 0; i < s.size(); ++i) EXPECT_GT(s.rate_ratio[i], 0.);
      ASSERT_EQ(ref.profiles.size(), 2u);

      // The same end time with tighter tolerances (time step / 4) and a finer mesh.
      p.final_time = s.time.back();
      p.stop_delta_u = 0.5;
      EvolutionParameters tight = p;
      tight.max_increment /= 4.;
      tight.error_tolerance /= 4.;
      const EvolutionResult rt = run_contact_evolution(tight);
      print("  time step / 4", rt);
      EvolutionParameters fine = p;
      fine.mesh.elements_per_contact_radius *= 2.;
      const EvolutionResult rf = run_contact_evolution(fine);
      print("  mesh x 2", rf);
      const double du = s.delta_u.back();
      std::printf("  Delta u change: time step %.3e, mesh %.3e (relative)\n", rt.series.delta_u.back() / du - 1.,
                  rf.series.delta_u.back() / du - 1.);
      EXPECT_LT(std::abs(rt.series.delta_u.back() / du - 1.), 0.01);
      EXPECT_LT(std::abs(rf.series.delta_u.back() / du - 1.), 0.01);
      EXPECT_LT(std::abs(delta_u_at(rt.series, 0.5 * s.time.back()) / delta_u_at(s, 0.5 * s.time.back()) - 1.), 0.01);
    }
}

namespace
{
  struct InterruptedRun
  {
    EvolutionResult full, part, rest;  // uninterrupted; stopped half-way; resumed from its checkpoint
  };

  /// `p` uninterrupted, then stopped after half its steps with a checkpoint in `file`, then
  /// resumed from that checkpoint; the resumed series must be the uninterrupted ones, bitwise.
  InterruptedRun interrupt_and_resume(const EvolutionParameters &p, const std::string &file)
  {
    InterruptedRun r;
    r.full = run_contact_evolution(p);
    std::filesystem::remove(file);
    EvolutionParameters first = p;
    first.max_steps = r.full.steps / 2;
    ContactEvolution interrupted(first);
    interrupted.set_checkpoint_file(file);
    r.part = interrupted.run();
    EXPECT_EQ(r.part.stop_reason, "maximum number of steps");
    ContactEvolution resumed(p);
    resumed.resume_from(file);
    r.rest = resumed.run();
    print("uninterrupted", r.full);
    print("resumed", r.rest);
    EXPECT_EQ(r.rest.steps, r.full.steps);
    EXPECT_EQ(r.rest.rejected_steps, r.full.rejected_steps);
    EXPECT_EQ(r.rest.series.size(), r.full.series.size());
    // Bitwise: every series, every value (time steps included).
    const auto full_columns = r.full.series.columns(), rest_columns = r.rest.series.columns();
    for (std::size_t k = 0; k < full_columns.size(); ++k)
      EXPECT_EQ(*rest_columns[k].second, *full_columns[k].second) << full_columns[k].first;
    EXPECT_EQ(r.rest.profiles.size(), r.full.profiles.size());
    return r;
  }
}  // namespace

TEST(ContactEvolution, ResumeGivesTheUninterruptedResult)
{
  EvolutionParameters p = short_run(1.);
  p.checkpoint_interval = 5;
  p.initial_time_step = 20.;  // too long: rejected steps fill the step controller's history
  const InterruptedRun r = interrupt_and_resume(p, "evolution_checkpoint.h5");
  EXPECT_GT(r.full.rejected_steps, 0u);
}

TEST(ContactEvolution, ResumeWithTheDissolvedSurfaceMeshGivesTheUninterruptedResult)
{
  EvolutionParameters p = short_run(1.);
  p.checkpoint_interval = 5;
  p.mesh.follow_dissolved_surface = true;
  p.mesh.surface_update = 0.01;  // several updates in this short run
  const InterruptedRun r = interrupt_and_resume(p, "evolution_surface_checkpoint.h5");
  EXPECT_GT(r.full.surface_updates, 3u);
  EXPECT_LT(r.part.surface_updates, r.full.surface_updates);
  EXPECT_EQ(r.rest.surface_updates, r.full.surface_updates);

  // The same checkpoint with the undissolved sphere's compliance would silently change the run.
  EvolutionParameters sphere = p;
  sphere.mesh.follow_dissolved_surface = false;
  ContactEvolution other(sphere);
  other.resume_from("evolution_surface_checkpoint.h5");
  EXPECT_THROW(other.run(), InputError);
}

// Near the largest refined zone (0.8 R) a re-mesh cannot enlarge the zone: the run keeps its
// mesh (it re-meshed at every step before) and stops at 'Stop contact radius'.
TEST(ContactEvolution, LargeFlatStopsAtTheContactRadius)
{
  EvolutionParameters p;
  p.geometry.family = ContactFamily::grain_wall;
  p.geometry.initial_flat_radius = 0.45 * p.geometry.grain_radius;
  p.stop_contact_radius = 0.58;  // re-meshes are due from a = 0.7 x 0.8 R = 0.56 R
  p.profile_delta_u = {};
  const EvolutionResult r = run_contact_evolution(p);
  print("a0 = 0.45 R, stop a = 0.58 R", r);
  EXPECT_EQ(r.stop_reason, "stop contact radius");
  EXPECT_GE(r.series.contact_radius.back(), 0.58 * p.geometry.grain_radius);
  EXPECT_LT(r.series.contact_radius.back(), 0.59 * p.geometry.grain_radius);
  std::size_t beyond = 0;  // steps at a > 0.56 R
  for (const double a : r.series.contact_radius) beyond += a > 0.56 * p.geometry.grain_radius;
  EXPECT_GT(beyond, 3u);
  EXPECT_EQ(r.remeshes, 0u);
}

TEST(ContactEvolution, BadInput)
{
  EvolutionParameters p;
  p.normal_force = 0.;
  EXPECT_THROW(ContactEvolution e(p), InputError);
  p = EvolutionParameters();
  p.retardation_fr = 2.;
  EXPECT_THROW(ContactEvolution e(p), InputError);
  p = EvolutionParameters();
  p.geometry.initial_flat_radius = 40e-6;
  EXPECT_THROW(ContactEvolution e(p), InputError);
  p = EvolutionParameters();
  p.max_increment = 0.;
  EXPECT_THROW(ContactEvolution e(p), InputError);
  p = EvolutionParameters();
  p.stop_contact_radius = 0.8;  // beyond the largest refined zone
  EXPECT_THROW(ContactEvolution e(p), InputError);
}
