// The flat geometry in the DEM and the chain (common/flat_geometry.h): the effective flat with
// phi = 1 is the cap bitwise in a small pack's creep and in the chain; with phi < 1 a DEM contact
// and a chain trajectory are the calibration's one-contact model of the same contact at the same
// force (prepared flats included: the calibration and the aggregate must agree); a calibrated
// law file's geometry is used by a run, and an input that contradicts it is refused.
#include "../../aggregate_dem/aggregate_creep.h"
#include "../../chain/chain_creep.h"
#include "../../calibration/convergence_path.h"
#include "../../common/input_error.h"
#include "../../common/parameters.h"
#include "../../laws/cap_flat_geometry.h"
#include "../../laws/eq7_calibrated_file.h"
#include "../../laws/effective_flat_geometry.h"
#include "prepared_test_pack.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace pscreep;
using namespace pscreep::laws;
using namespace pscreep::chain;
using namespace pscreep::aggregate_dem;
using namespace pscreep::calibration;

namespace
{
  const Material quartz;
  const EffectiveFlatGeometry phi_one(1.), phi_measured(0.69);

  ChainResult chain_run(const ChainSetup &setup, const FlatGeometry &g, double stop_strain, double rtol)
  {
    const GrainChain chain(setup, quartz, default_contact_law(), g);
    ChainRunParameters run;
    run.stop_strain = stop_strain;
    run.report_strains = {stop_strain};
    run.integrator.relative_tolerance = rtol;
    return run_chain_creep(chain, quartz.kinetics(873., 1.), Eq7RateLaw(), run);
  }

  struct PackRun
  {
    CreepSeries series;
    std::vector<double> dissolved;
  };
  PackRun pack_creep(const pscreep_test::PreparedTestPack &p, const FlatGeometry &g)
  {
    static const Eq7RateLaw law;
    CreepParameters s;
    s.max_steps = 25;
    s.report_strains = {0.001};
    s.report_porosities = {};
    ContactMemoryMap memory = p.memory;
    memory.set_flat_geometry(p.pack, g);
    AggregateCreep creep(p.pack, memory, p.law, EquilibriumParameters(), law, quartz.kinetics(873., 1.), s);
    creep.setup();
    creep.run("", nullptr, [](const std::string &) {});
    return {creep.series(), creep.memory().dissolved()};
  }
}  // namespace

TEST(FlatGeometryInTheAggregate, FractionOneIsTheCapBitwiseInTheChain)
{
  ChainSetup s;
  s.loading = ChainLoading::isostatic;
  const ChainResult cap = chain_run(s, default_flat_geometry(), 0.03, 1e-5), one = chain_run(s, phi_one, 0.03, 1e-5);
  ASSERT_GT(cap.time.size(), 10u);
  EXPECT_EQ(cap.time, one.time);
  EXPECT_EQ(cap.strain, one.strain);
  EXPECT_EQ(cap.grain_grain.a, one.grain_grain.a);
  EXPECT_EQ(cap.grain_wall.a0, one.grain_wall.a0);
  // phi < 1 converges faster from the start: (1 - phi^2) of the dissolution instead of ~0.
  const ChainResult eff = chain_run(s, phi_measured, 0.03, 1e-5);
  EXPECT_LT(eff.time_at_strain.at(0.03), cap.time_at_strain.at(0.03));
}

TEST(FlatGeometryInTheAggregate, FractionOneIsTheCapBitwiseInThePackCreep)
{
  const pscreep_test::PreparedTestPack p(30, 5);
  const PackRun cap = pack_creep(p, default_flat_geometry()), one = pack_creep(p, phi_one);
  ASSERT_EQ(cap.series.size(), 26u);
  for (const auto &c : CreepSeries::names_and_units())
    EXPECT_EQ(cap.series.columns.at(c.first), one.series.columns.at(c.first)) << c.first;
  EXPECT_EQ(cap.dissolved, one.dissolved);
  // A prepared pack is as prepared under any phi before it dissolves (stress-free stays so).
  ContactMemoryMap m = p.memory;
  m.set_flat_geometry(p.pack, phi_measured);
  for (const auto &[key, e] : m.entries()) EXPECT_EQ(e.a0, p.memory.entries().at(key).a0);
}

TEST(FlatGeometryInTheAggregate, ADemContactIsTheCalibrationsOneContactModel)
{
  // Sphere 0 on wall 0 and sphere 1 beside it, both contacts with a prepared flat: at every
  // Delta u, placed at the approach of the calibration's model at force N, the DEM contact
  // carries N, has the model's elastic flat and the model's stressed radius.
  const double R = 40e-6, N = 0.3, a0_start = 2.5e-6;
  SpherePack pack;
  pack.box.setConstant(1e-3);
  pack.radius = {R, R};
  pack.position = {Eigen::Vector3d(R, 5e-4, 5e-4), Eigen::Vector3d(3. * R, 5e-4, 5e-4)};
  const ContactLaw law{quartz.contact_modulus_grain_grain(), quartz.contact_modulus_grain_wall(), 0.};
  ContactMemoryMap memory(2, phi_measured);
  const FamilyContact gg = FamilyContact::identical_grains(ContactFamily::grain_grain, R),
                      gw = FamilyContact::identical_grains(ContactFamily::grain_wall, R);
  memory.remember(pack, 0, 1, a0_start, gg.centre_distance(a0_start));
  memory.remember(pack, 0, 2, a0_start, gw.centre_distance(a0_start));  // j = n + 0: wall x = 0
  Eq7TrajectoryCase c;
  c.grain_radius = R;
  c.force = N;
  c.initial_flat_radius = a0_start;
  c.family = ContactFamily::grain_grain;
  const ContactAtConstantForce model_gg(c, quartz, default_contact_law(), phi_measured);
  c.family = ContactFamily::grain_wall;
  const ContactAtConstantForce model_gw(c, quartz, default_contact_law(), phi_measured);
  for (double du : {0., 1e-9, 1e-7, 1e-6, 3e-6})
    {
      memory.set_dissolved(pack, {du, du});
      const ContactState s_gw = model_gw.state(du), s_gg = model_gg.state(du);
      pack.position[0].x() = gw.centre_distance(a0_start) - du - s_gw.approach;
      pack.position[1].x() = pack.position[0].x() + gg.centre_distance(a0_start) - du - s_gg.approach;
      for (const auto &[j, model, s] : {std::tuple{1u, &model_gg, s_gg}, std::tuple{2u, &model_gw, s_gw}})
        {
          const ContactForce f = evaluate_contact(pack, memory, law, 0, j);
          EXPECT_NEAR(f.state.force / N, 1., 1e-9) << "j " << j << " du " << du;
          EXPECT_NEAR(f.a0 / model->flat_radius(du), 1., 1e-12) << "j " << j << " du " << du;
          EXPECT_NEAR(f.state.radius / s.radius, 1., 1e-9) << "j " << j << " du " << du;
          if (du == 0.)
            {
              EXPECT_EQ(f.a0, memory.find(0, j)->a0_cap);  // the prepared flat, as prepared
            }
          else
            {
              EXPECT_LT(f.a0, 0.999 * memory.find(0, j)->a0_cap);
            }
        }
    }
}

TEST(FlatGeometryInTheAggregate, TwoGrainChainFollowsTheCalibrationsConvergencePath)
{
  // Oedometric 2-grain chain: every contact at N = 4 r^2 p, flats prepared (2.5 and 9.4 um).
  // Its grain-grain contact reaches each convergence at the time of the calibration's
  // quadrature (ConvergencePath) of the same contact, to 1e-4 (measured 8e-6: ODE at 1e-9 vs quadrature).
  ChainSetup s;
  s.n_grains = 2;
  const double N = 4. * s.radius * s.radius * s.pressure;
  const ChainResult r = chain_run(s, phi_measured, 0.02, 1e-9);
  ASSERT_EQ(r.stop_reason, "stop strain");
  const Eq7RateLaw law;
  for (const auto &[family, series, a0] :
       {std::tuple{ContactFamily::grain_grain, &r.grain_grain, s.initial_flat_grain_grain},
        std::tuple{ContactFamily::grain_wall, &r.grain_wall, s.initial_flat_grain_wall}})
    {
      Eq7TrajectoryCase c;
      c.family = family;
      c.grain_radius = s.radius;
      c.force = N;
      c.initial_flat_radius = a0;
      const ContactAtConstantForce model(c, quartz, default_contact_law(), phi_measured);
      const double du_end = series->delta_u.back();
      const ConvergencePath path(c, quartz, model.convergence(du_end), default_contact_law(), phi_measured);
      std::vector<double> levels, times;
      for (std::size_t k = 1; k < r.time.size(); ++k)
        {
          const double du = series->delta_u[k];
          EXPECT_NEAR(series->a0[k] / model.flat_radius(du), 1., 1e-13);
          EXPECT_NEAR(series->a[k] / model.state(du).radius, 1., 1e-13);
          if (du > 1e-3 * du_end)
            {
              levels.push_back(model.convergence(du));
              times.push_back(r.time[k]);
            }
        }
      ASSERT_GT(levels.size(), 10u);
      const std::vector<double> t_path = path.times_to_convergence(law, levels);
      double worst = 0.;
      for (std::size_t k = 0; k < levels.size(); ++k) worst = std::max(worst, std::abs(t_path[k] / times[k] - 1.));
      std::cout << family_name(family) << ": " << levels.size() << " states, largest time difference " << worst << "\n";
      EXPECT_LT(worst, 1e-4) << family_name(family);
    }
}

TEST(FlatGeometryInTheAggregate, ARunUsesTheGeometryOfItsLawFileAndRefusesAnother)
{
  // The shipped law file records no geometry: fitted with the cap.
  const Eq7RateLaw shipped = Eq7RateLaw::from_calibrated_file(PSCREEP_SOURCE_DIR "/examples/calibrated/quartz_eq7.json",
                                                              "Rate law/Coefficients file");
  ASSERT_TRUE(shipped.flat_geometry);
  EXPECT_EQ(shipped.flat_geometry->description(), CapFlatGeometry().description());
  // A file that records the effective flat.
  CalibratedEq7Law recorded = read_calibrated_law_file(PSCREEP_SOURCE_DIR "/examples/calibrated/quartz_eq7.json", "x");
  recorded.flat_geometry = flat_geometry_json(phi_measured);
  std::ofstream("law_effective_flat.json") << calibrated_law_file_json(recorded).dump(2);
  const Eq7RateLaw effective =
    Eq7RateLaw::from_calibrated_file("law_effective_flat.json", "Rate law/Coefficients file");
  EXPECT_EQ(effective.flat_geometry->description(), phi_measured.description());

  auto input = [](const std::string &text) {
    auto p = std::make_unique<FlatGeometryParameters>();
    dealii::ParameterHandler prm;
    p->add_parameters(prm);
    prm.parse_input_from_string("subsection Flat geometry\n" + text + "end\n");
    return p;
  };
  // The input's default takes the law's geometry; the same one is accepted; another is refused.
  EXPECT_EQ(run_flat_geometry(*input(""), effective.flat_geometry, effective.source)->description(),
            phi_measured.description());
  EXPECT_EQ(run_flat_geometry(*input(" set Model = effective flat\n set Flat fraction = 0.69\n"),
                              effective.flat_geometry, effective.source)
              ->description(),
            phi_measured.description());
  EXPECT_THROW(run_flat_geometry(*input(" set Model = effective flat\n set Flat fraction = 0.5\n"),
                                 effective.flat_geometry, effective.source),
               InputError);
  EXPECT_THROW(run_flat_geometry(*input(" set Model = effective flat\n"), shipped.flat_geometry, shipped.source),
               InputError);
  // An explicit cap is a choice, told from the default (auto): refused under the effective-flat law,
  // accepted under the cap law; `auto` written out is the default.
  EXPECT_THROW(run_flat_geometry(*input(" set Model = cap\n"), effective.flat_geometry, effective.source), InputError);
  EXPECT_EQ(run_flat_geometry(*input(" set Model = cap\n"), shipped.flat_geometry, shipped.source)->description(),
            CapFlatGeometry().description());
  EXPECT_EQ(run_flat_geometry(*input(" set Model = auto\n"), effective.flat_geometry, effective.source)->description(),
            phi_measured.description());
  // Coefficients from the input: no law geometry, the input's is used.
  EXPECT_EQ(
    run_flat_geometry(*input(" set Model = effective flat\n set Flat fraction = 0.5\n"), nullptr, "")->description(),
    EffectiveFlatGeometry(0.5).description());
  try
    {
      run_flat_geometry(*input(" set Model = effective flat\n set Flat fraction = 0.5\n"), effective.flat_geometry,
                        effective.source);
    }
  catch (const InputError &e)
    {
      const std::string m = e.what();
      EXPECT_NE(m.find("contradicts"), std::string::npos) << m;
      EXPECT_NE(m.find("law_effective_flat.json"), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
}
