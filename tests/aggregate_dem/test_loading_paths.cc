// Loading paths (Loading/Path): the box row of a solve that moves some axes only agrees with
// finite differences, in a box and in a cell; the oedometric path holds an isostatic state
// and reports its lateral stresses; the triaxial path meets both stresses, and says so when
// it cannot reach sigma_zz instead; the oedometric creep of a periodic cell keeps its lateral lengths.
#include "../../aggregate_dem/aggregate_creep.h"
#include "../../aggregate_dem/compaction.h"
#include "../../aggregate_dem/loading_path.h"
#include "../../common/input_error.h"
#include "../../laws/eq7_rate_law.h"
#include "box_derivative_check.h"
#include "prepared_test_pack.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

using namespace pscreep;
using namespace pscreep::aggregate_dem;

namespace
{
  constexpr double p_c = 40e6;

  // A prepared 80-sphere pack compacted tightly to p_c on the isostatic path.
  struct Loaded : pscreep_test::PreparedTestPack
  {
    explicit Loaded(Boundary b) : PreparedTestPack(80, 3, b)
    {
      QuasiStaticEquilibrium eq(law, tight());
      report = eq.solve_stress_controlled(pack, memory, p_c);
    }
    static EquilibriumParameters tight()
    {
      EquilibriumParameters s;
      s.force_tolerance = 1e-9;
      return s;
    }
    EquilibriumReport report;
  };
  const Loaded &loaded(Boundary b)
  {
    static const Loaded walls(Boundary::walls), cell(Boundary::periodic);
    return b == Boundary::walls ? walls : cell;
  }

  LoadingParameters path(LoadingPath p, double ratio = 1.)
  {
    LoadingParameters l;
    l.path = p;
    l.axial_stress_ratio = ratio;
    return l;
  }
}  // namespace

TEST(LoadingPaths, TheBoxRowOfSomeAxesMatchesFiniteDifferences)
{
  for (Boundary b : {Boundary::walls, Boundary::periodic})
    for (const BoxAxes &axes : {BoxAxes(0., 0., 1.), BoxAxes(1., 1., 0.)})
      {
        // Off equilibrium and not a cube (L_x = L_y, as the lateral unknown needs).
        SpherePack pack = loaded(b).pack;
        pack.strain_affinely(Eigen::Vector3d(0.999, 0.999, 0.998));
        PackEnergy energy(loaded(b).law, 0.3);
        energy.set_box_axes(axes);
        energy.rebuild(pack, loaded(b).memory);
        std::ostringstream what;
        what << boundary_name(b) << " axes " << axes.transpose();
        pscreep_test::expect_box_row_matches_differences(energy, pack, p_c, what.str());
      }
}

TEST(LoadingPaths, TheOedometricPathHoldsAnIsostaticStateAndItsLateralStress)
{
  // The isostatic state under sigma_v = its own sigma_zz is an oedometric equilibrium: the
  // solve keeps it, and the lateral stresses are the isostatic state's.
  for (Boundary b : {Boundary::walls, Boundary::periodic})
    {
      const Loaded &l = loaded(b);
      const Eigen::Vector3d sigma = l.report.axis_stress;
      EXPECT_NEAR(sigma.mean(), p_c, 1e-7 * p_c);
      EXPECT_GT(std::abs(sigma[2] - p_c), 1e-4 * p_c);  // the test would not see a wrong axis set
      SpherePack pack = l.pack;
      QuasiStaticEquilibrium eq(l.law, Loaded::tight());
      eq.set_box_axes(path(LoadingPath::oedometric).stress_axes());
      const EquilibriumReport r = eq.solve_stress_controlled(pack, l.memory, sigma[2]);
      EXPECT_EQ(pack.box[0], l.pack.box[0]);
      EXPECT_EQ(pack.box[1], l.pack.box[1]);
      EXPECT_NEAR(pack.box[2], l.pack.box[2], 1e-9 * l.pack.box[2]) << boundary_name(b);
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(r.axis_stress[a], sigma[a], 1e-6 * p_c) << boundary_name(b) << a;
    }
}

TEST(LoadingPaths, OedometricCompactionHoldsTheLateralLengthsAndLoadsTheAxis)
{
  const pscreep_test::PreparedTestPack prepared(80, 3);
  SpherePack pack = prepared.pack;
  QuasiStaticEquilibrium eq(prepared.law, EquilibriumParameters());
  CompactionParameters c;
  c.pressures = {"0, 40e6, 80e6"};
  const auto records = dry_compaction(pack, prepared.memory, eq, c, false, path(LoadingPath::oedometric));
  ASSERT_EQ(records.size(), 3u);
  for (const auto &r : records)
    {
      EXPECT_EQ(r.statistics.box[0], prepared.pack.box[0]);
      EXPECT_EQ(r.statistics.box[1], prepared.pack.box[1]);
      if (r.target_pressure == 0.) continue;
      EXPECT_NEAR(r.statistics.p_z, r.target_pressure, 1e-6 * r.target_pressure);
      const double K0 = 0.5 * (r.statistics.p_x + r.statistics.p_y) / r.statistics.p_z;
      EXPECT_GT(K0, 0.2);
      EXPECT_LT(K0, 1.);  // the lateral walls carry less than the axis
    }
  EXPECT_LT(records[2].statistics.box[2], records[1].statistics.box[2]);
}

TEST(LoadingPaths, TheTriaxialPathMeetsBothStresses)
{
  for (Boundary b : {Boundary::walls, Boundary::periodic})
    for (double R : {1., 1.04})
      {
        static double axial_at_R1 = 0.;  // L_z of the last R = 1 state
        const Loaded &l = loaded(b);
        SpherePack pack = l.pack;
        QuasiStaticEquilibrium eq(l.law, Loaded::tight());
        const LoadingParameters tri = path(LoadingPath::triaxial, R);
        eq.set_box_axes(tri.stress_axes());
        const EquilibriumReport r = stress_controlled_on_path(tri, eq, pack, l.memory, p_c);
        const double area = pack.box[0] * pack.box[1];
        EXPECT_LE(std::abs(r.axis_stress[2] - R * p_c) * area, 1e-9) << boundary_name(b) << " R " << R;
        EXPECT_NEAR(0.5 * (r.axis_stress[0] + r.axis_stress[1]), p_c, 1e-7 * p_c);
        EXPECT_EQ(pack.box[0], pack.box[1]);
        // R = 1 frees the shape of the cube: a little strain between the axes, the same porosity.
        const double phi = 1. - solid_volume(pack, l.memory) / pack.volume();
        const double phi_iso = 1. - solid_volume(l.pack, l.memory) / l.pack.volume();
        if (R == 1.)
          {
            EXPECT_NEAR(phi, phi_iso, 2e-3) << boundary_name(b);
            axial_at_R1 = pack.box[2];
          }
        else EXPECT_LT(pack.box[2], axial_at_R1) << boundary_name(b);  // a larger axial stress shortens the axis
      }
}

TEST(LoadingPaths, TheTriaxialPathSaysWhenItCannotReachTheAxialStress)
{
  const Loaded &l = loaded(Boundary::walls);
  SpherePack pack = l.pack;
  QuasiStaticEquilibrium eq(l.law, EquilibriumParameters());
  const LoadingParameters tri = path(LoadingPath::triaxial, 2.);
  eq.set_box_axes(tri.stress_axes());
  try
    {
      stress_controlled_on_path(tri, eq, pack, l.memory, p_c);
      ADD_FAILURE() << "a frictionless pack under free lateral stress carried sigma_1 = 2 sigma_3";
    }
  catch (const ConvergenceError &e)
    {
      EXPECT_NE(std::string(e.what()).find("the pack rearranging"), std::string::npos) << e.what();
    }
}

TEST(LoadingPaths, OedometricCreepOfACellKeepsItsLateralLengths)
{
  const pscreep_test::PreparedTestPack cell(80, 3, Boundary::periodic);
  static laws::Eq7RateLaw law;
  const Material q;
  CreepParameters s;
  s.confining_pressure = 80e6;
  s.max_steps = 8;
  AggregateCreep creep(cell.pack, cell.memory, cell.law, EquilibriumParameters(), law, q.kinetics(873., 1.), s,
                       path(LoadingPath::oedometric));
  creep.setup();
  creep.run("", nullptr, [](const std::string &) {});
  const auto &c = creep.series().columns;
  ASSERT_GT(c.at("time").size(), 8u);
  for (std::size_t k = 0; k < c.at("time").size(); ++k)
    {
      EXPECT_EQ(c.at("strain_x")[k], 0.);
      EXPECT_EQ(c.at("strain_y")[k], 0.);
      EXPECT_NEAR(c.at("p_z")[k], 80e6, 1e-6 * 80e6);
      EXPECT_NEAR(c.at("volumetric_strain")[k], c.at("strain")[k], 1e-15);
    }
  EXPECT_GT(c.at("strain").back(), c.at("strain")[1]);
  const auto summary = creep.summary();
  EXPECT_EQ(summary["loading_path"], "oedometric");
  EXPECT_GT(summary["final"]["K0"].get<double>(), 0.2);
  EXPECT_LT(summary["final"]["K0"].get<double>(), 1.);
  EXPECT_EQ(summary["final"]["strain_per_axis"][0].get<double>(), 0.);
}

TEST(LoadingPaths, AFasterStrainRateNeedsALargerAxialStress)
{
  // The strain-rate path: L_z follows the rate exactly, the lateral stress is sigma_3, and
  // sigma_zz is what the creep needs: above sigma_3 for a rate faster than the pack's own
  // creep at sigma_3 (about 1e-5 / s at 1 % strain, 873 K, 80 MPa), below it for a slower one.
  const pscreep_test::PreparedTestPack pack(80, 3);
  static laws::Eq7RateLaw law;
  const Material q;
  double final_stress[2] = {0., 0.};
  for (int k = 0; k < 2; ++k)
    {
      const double rate = k == 0 ? 1e-6 : 1e-4;
      LoadingParameters l = path(LoadingPath::strain_rate);
      l.axial_strain_rate = rate;
      CreepParameters s;
      s.confining_pressure = 80e6;
      s.stop_strain = 0.01;
      s.report_strains = {0.005};
      s.report_porosities = {};
      AggregateCreep creep(pack.pack, pack.memory, pack.law, EquilibriumParameters(), law, q.kinetics(873., 1.), s, l);
      creep.setup();
      creep.run("", nullptr, [](const std::string &) {});
      const auto &c = creep.series().columns;
      for (std::size_t i = 0; i < c.at("time").size(); ++i)
        {
          EXPECT_NEAR(c.at("strain")[i], rate * c.at("time")[i], 1e-14) << i;
          if (i > 0)  // (t = 0: the loaded cube, whose mean of the three stresses is sigma_3)
            {
              EXPECT_NEAR(0.5 * (c.at("p_x")[i] + c.at("p_y")[i]), 80e6, 1e-6 * 80e6) << i;
            }
        }
      EXPECT_EQ(creep.stop_reason(), "stop strain");
      EXPECT_NEAR(creep.summary()["time_at_strain"]["0.005"].get<double>(), 0.005 / rate, 1e-9 / rate);
      final_stress[k] = c.at("p_z").back();
      std::cout << "MEASURED rate " << rate << " 1/s: sigma_zz at 1 % strain " << final_stress[k] << " Pa, "
                << creep.summary()["steps"] << " steps\n";
    }
  EXPECT_LT(final_stress[0], 80e6);
  EXPECT_GT(final_stress[1], 80e6);
}
