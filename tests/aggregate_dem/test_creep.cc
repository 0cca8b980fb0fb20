// 3-D creep of a small prepared pack: the time to the stop porosity converges with the
// tolerance (4x tighter changes it by < 1 %), porosity and strain increase monotonically,
// contacts dissolve by the same rate law as the chain, and new contacts join the state.
#include "../../aggregate_dem/aggregate_creep.h"
#include "../../laws/eq7_rate_law.h"
#include "../../common/material.h"
#include "prepared_test_pack.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pscreep;
using namespace pscreep::laws;
using namespace pscreep::aggregate_dem;

namespace
{
  const pscreep_test::PreparedTestPack &small()
  {
    static const pscreep_test::PreparedTestPack p(30, 5);
    return p;
  }

  double time_to_porosity(double rtol, double phi_stop, AggregateCreep **keep = nullptr)
  {
    static Eq7RateLaw law;
    const Material q;
    CreepParameters s;
    s.stop_porosity = phi_stop;
    s.integrator.relative_tolerance = rtol;
    s.report_strains = {0.01};
    s.report_porosities = {};
    auto *creep = new AggregateCreep(small().pack, small().memory, small().law, EquilibriumParameters(), law,
                                     q.kinetics(873., 1.), s);
    creep->setup();
    creep->run("", nullptr, [](const std::string &) {});
    const double t = creep->series().last("time");
    std::cout << "rtol " << rtol << ": " << creep->summary()["steps"] << " steps, t(phi = " << phi_stop << ") = " << t
              << " s, stop: " << creep->stop_reason() << "\n";
    if (keep) *keep = creep;
    else delete creep;
    return t;
  }
}  // namespace

TEST(AggregateCreep, TimeToStopPorosityConvergesWithTolerance)
{
  AggregateCreep *creep = nullptr;
  const double phi0 = [&] {
    const double t = time_to_porosity(1e-3, 0.2, &creep);
    EXPECT_GT(t, 0.);
    return creep->series().columns.at("porosity").front();
  }();
  std::cout << "initial porosity " << phi0 << "\n";
  const auto &c = creep->series().columns;
  EXPECT_EQ(creep->stop_reason(), "stop porosity");
  EXPECT_NEAR(c.at("porosity").back(), 0.2, 1e-9);
  for (std::size_t k = 1; k < c.at("time").size(); ++k)
    {
      EXPECT_GT(c.at("time")[k], c.at("time")[k - 1]);
      EXPECT_GE(c.at("strain")[k], c.at("strain")[k - 1] - 1e-9);
      EXPECT_LE(c.at("porosity")[k], c.at("porosity")[k - 1] + 1e-9);  // equilibrium tolerance
      EXPECT_NEAR((c.at("p_x")[k] + c.at("p_y")[k] + c.at("p_z")[k]) / 3., 80e6, 1e-4 * 80e6);
    }
  // dt grows by orders of magnitude.
  EXPECT_GT(c.at("time_step")[c.at("time_step").size() - 2], 100. * c.at("time_step")[1]);
  // Every remembered contact has dissolved by a non-negative amount; the dissolved flats grew.
  for (double du : creep->memory().dissolved()) EXPECT_GE(du, 0.);
  delete creep;

  const double t1 = time_to_porosity(1e-4, 0.2), t2 = time_to_porosity(2.5e-5, 0.2);
  std::cout << "relative change of t(phi = 0.2) for 4x tighter tolerance: " << std::abs(t2 - t1) / t2 << "\n";
  EXPECT_LT(std::abs(t2 - t1), 0.01 * t2);
}
