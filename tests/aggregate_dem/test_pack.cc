// Random packs: generation, cell list, reproducibility, bad input; preparation and dry
// compaction of a small pack: force balance of every sphere and of the walls, isotropy,
// stress-free assignment, stress vs strain control.
#include "../../aggregate_dem/cell_list.h"
#include "../../aggregate_dem/compaction.h"
#include "../../aggregate_dem/pack_energy.h"
#include "../../aggregate_dem/preparation.h"
#include "../../common/input_error.h"
#include "../../common/material.h"
#include "../../laws/digby_contact_law.h"
#include "../../laws/hertz_contact_law.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <random>
#include <set>

using namespace pscreep;
using namespace pscreep::aggregate_dem;

namespace
{
  ContactLaw quartz_law(double new_a0 = 0.)
  {
    const Material q;
    return {q.contact_modulus_grain_grain(), q.contact_modulus_grain_wall(), new_a0};
  }

  PackParameters small_pack(unsigned int n, std::uint64_t seed = 7)
  {
    PackParameters s;
    s.n_spheres = n;
    s.seed = seed;
    return s;
  }

  // Net force on every sphere and the force on each wall, from the contact list.
  void force_balance(const SpherePack &pack, const std::vector<ContactForce> &contacts,
                     std::vector<Eigen::Vector3d> &net, double wall[6])
  {
    net.assign(pack.size(), Eigen::Vector3d::Zero());
    for (int w = 0; w < 6; ++w) wall[w] = 0.;
    for (const ContactForce &c : contacts)
      {
        net[c.i] -= c.state.force * c.normal;
        if (c.j < pack.size()) net[c.j] += c.state.force * c.normal;
        else wall[c.j - pack.size()] += c.state.force;
      }
  }

  // A prepared 60-sphere pack (one cycle) shared by the tests below.
  struct Prepared
  {
    SpherePack pack;
    ContactMemoryMap memory;
    PreparationResult result;
    ContactLaw law;
    double seconds = 0.;
    Prepared()
    {
      pack = generate_random_pack(small_pack(60));
      PreparationParameters ps;
      ps.cycles = 1;
      PackPreparation prep(ps, quartz_law(), EquilibriumParameters());
      const auto t0 = std::chrono::steady_clock::now();
      result = prep.run(pack, memory);
      seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      law = prep.law_after_preparation();
    }
  };
  const Prepared &prepared()
  {
    static const Prepared p;
    return p;
  }
}  // namespace

TEST(RandomPack, NoOverlapAndInsideTheBox)
{
  const SpherePack p = generate_random_pack(small_pack(300));
  ASSERT_EQ(p.size(), 300u);
  EXPECT_NEAR(1. - p.sphere_volume() / std::pow(p.box[0], 3), 0.8, 1e-12);
  double mean = 0., var = 0.;
  for (double r : p.radius) mean += r / p.size();
  for (double r : p.radius) var += (r - mean) * (r - mean) / p.size();
  EXPECT_NEAR(mean, 40e-6, 0.5e-6);
  EXPECT_NEAR(std::sqrt(var), 2.7e-6, 0.3e-6);
  for (std::size_t i = 0; i < p.size(); ++i)
    {
      for (int c = 0; c < 3; ++c)
        {
          EXPECT_GE(p.position[i][c], p.radius[i]);
          EXPECT_LE(p.position[i][c], p.box[0] - p.radius[i]);
        }
      for (std::size_t j = i + 1; j < p.size(); ++j)
        EXPECT_GE((p.position[i] - p.position[j]).norm(), p.radius[i] + p.radius[j]);
    }
}

TEST(RandomPack, SameSeedSamePack)
{
  const SpherePack a = generate_random_pack(small_pack(100, 3)), b = generate_random_pack(small_pack(100, 3));
  const SpherePack c = generate_random_pack(small_pack(100, 4));
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(a.position, b.position);
  EXPECT_NE(a.position, c.position);
}

TEST(RandomPack, BadInput)
{
  auto expect_input_error = [](PackParameters s) { EXPECT_THROW(generate_random_pack(s), InputError); };
  PackParameters s = small_pack(10);
  s.n_spheres = 0;
  expect_input_error(s);
  s = small_pack(10);
  s.radius_std = s.mean_radius;  // std >= mean
  expect_input_error(s);
  s = small_pack(200);
  s.initial_porosity = 0.4;  // far below random sequential addition
  s.max_attempts = 2000;
  expect_input_error(s);
  s = small_pack(10);
  s.initial_porosity = 1.2;
  expect_input_error(s);
}

TEST(CellList, SameClosePairsAsAllPairs)
{
  SpherePack p = generate_random_pack(small_pack(400));
  p.scale(1.);
  for (auto &x : p.position) x *= 0.75;  // denser, with overlaps
  p.box *= 0.75;
  const double skin = 5e-6;
  std::vector<std::pair<unsigned int, unsigned int>> brute;
  for (unsigned int i = 0; i < p.size(); ++i)
    for (unsigned int j = i + 1; j < p.size(); ++j)
      if ((p.position[i] - p.position[j]).norm() < p.radius[i] + p.radius[j] + skin) brute.emplace_back(i, j);
  EXPECT_GT(brute.size(), 100u);
  EXPECT_EQ(CellList(p, skin).close_pairs(), brute);
}

// Moves measured from the box's affine map: a list that is not stale holds every touching pair
// and wall, over random contractions and expansions of the box with random non-affine moves up
// to the bound; a pure contraction that moves the far spheres by more than half the skin keeps the list.
TEST(PackEnergy, ListNotStaleAfterTheAffineMapHoldsEveryContact)
{
  SpherePack built = generate_random_pack(small_pack(400));
  for (auto &x : built.position) x *= 0.8;  // dense, with overlaps
  built.box *= 0.8;
  const ContactLaw law = quartz_law();
  const double skin = 0.1;  // mean radii
  const double half_skin = 0.5 * skin * built.mean_radius();
  PackEnergy energy(law, skin), absolute(law, skin);
  energy.measure_moves_from_affine_map(true);
  ContactMemoryMap memory(built.size());
  energy.rebuild(built, memory);
  absolute.rebuild(built, memory);
  std::set<std::pair<unsigned int, unsigned int>> listed;
  for (const auto &c : energy.candidates()) listed.emplace(c.i, c.j);

  SpherePack contracted = built;
  for (auto &x : contracted.position) x *= 0.99;
  contracted.box *= 0.99;
  EXPECT_GT(0.01 * built.box[0], 3. * half_skin);  // the far spheres move by three half skins
  EXPECT_FALSE(energy.stale(contracted));
  EXPECT_TRUE(absolute.stale(contracted));

  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(-1., 1.);
  unsigned int kept = 0, touching_checked = 0;
  for (int trial = 0; trial < 400; ++trial)
    {
      const double lambda = 1. + 0.03 * unit(rng);
      const double reach = half_skin * (0.2 + 1.2 * std::abs(unit(rng)));  // about the bound
      SpherePack moved = built;
      moved.box.setConstant(lambda * built.box[0]);
      for (auto &x : moved.position)
        {
          const Eigen::Vector3d d(unit(rng), unit(rng), unit(rng));
          x = lambda * x + reach * std::abs(unit(rng)) * d.normalized();
        }
      if (energy.stale(moved)) continue;
      ++kept;
      const unsigned int n = moved.size();
      for (unsigned int i = 0; i < n; ++i)
        {
          for (unsigned int j = i + 1; j < n; ++j)
            if ((moved.position[j] - moved.position[i]).norm() < moved.radius[i] + moved.radius[j])
              {
                ++touching_checked;
                EXPECT_TRUE(listed.count({i, j})) << "trial " << trial << ": pair " << i << "-" << j;
              }
          for (unsigned int w = 0; w < n_walls; ++w)
            if (wall_distance(moved, i, w, nullptr) < moved.radius[i])
              {
                EXPECT_TRUE(listed.count({i, n + w})) << "trial " << trial << ": wall " << w << " of " << i;
              }
        }
    }
  EXPECT_GT(kept, 50u);
  EXPECT_GT(touching_checked, 1000u);
}

TEST(Preparation, StressFreeAfterAssignmentAndRigid)
{
  const Prepared &P = prepared();
  std::cout << "60 spheres prepared (1 cycle) in " << P.seconds << " s, " << P.result.jamming_increments
            << " jamming increments, " << P.result.equilibrium_iterations << " iterations, " << P.result.flats_assigned
            << " flats at p = " << P.result.final_pressure << " Pa\n";
  EXPECT_GT(P.result.flats_assigned, 100u);
  EXPECT_EQ(P.memory.size(), P.result.flats_assigned);
  // Exactly stress-free: every remembered contact sits at approach 0.
  for (const auto &e : P.memory.entries())
    {
      const ContactForce c =
        evaluate_contact(P.pack, P.memory, P.law, ContactMemoryMap::first(e.first), ContactMemoryMap::second(e.first));
      EXPECT_LE(c.state.force, 1e-6);
      EXPECT_GT(c.a0, 0.);
    }
  // Rigid: a small isotropic contraction loads most contacts.
  SpherePack q = P.pack;
  for (auto &x : q.position) x *= 1. - 1e-4;
  q.box *= 1. - 1e-4;
  QuasiStaticEquilibrium eq(P.law, EquilibriumParameters());
  const EquilibriumReport rep = eq.solve_strain_controlled(q, P.memory);
  std::cout << "after 1e-4 contraction: " << rep.describe() << "\n";
  unsigned int loaded = 0;
  for (const ContactForce &c : find_contacts(q, P.memory, P.law)) loaded += c.remembered && c.state.force > 1e-6;
  std::cout << loaded << " of " << P.memory.size() << " contacts loaded\n";
  EXPECT_GT(loaded, 0.8 * P.memory.size());
  EXPECT_GT(rep.pressure, 1e4);  // Pa: stiff from the first strain on
}

TEST(Compaction, ForceBalanceAndIsotropy)
{
  const Prepared &P = prepared();
  SpherePack pack = P.pack;
  QuasiStaticEquilibrium eq(P.law, EquilibriumParameters());
  const auto records = dry_compaction(pack, P.memory, eq, CompactionParameters());
  ASSERT_EQ(records.size(), 4u);
  EXPECT_EQ(records[0].statistics.n_contacts, 0u);  // stress-free: no force-carrying contact
  for (std::size_t k = 1; k < records.size(); ++k)
    {
      const auto &s = records[k].statistics;
      std::cout << "p_c = " << records[k].target_pressure << ": porosity " << s.porosity << ", Z " << s.coordination
                << ", p_x/p_y/p_z = " << s.p_x << " " << s.p_y << " " << s.p_z << ", "
                << records[k].equilibrium.iterations << " iterations\n";
      EXPECT_LT(s.porosity, records[k - 1].statistics.porosity);
      EXPECT_NEAR(s.pressure, records[k].target_pressure, 1e-6 * records[k].target_pressure);
      // 60 spheres: ~20 contacts per wall, so the wall averages scatter by ~0.6/sqrt(20) ~ 13 %
      // (statistics, not solver error: the mean pressure above is exact to 1e-6).
      for (double p : {s.p_x, s.p_y, s.p_z}) EXPECT_NEAR(p, s.pressure, 0.25 * s.pressure);
    }
  std::vector<Eigen::Vector3d> net;
  double wall[6];
  force_balance(pack, find_contacts(pack, P.memory, P.law), net, wall);
  for (const auto &f : net) EXPECT_LE(f.norm(), 1e-6);
  double total = 0.;
  for (double w : wall) total += w;
  for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(wall[2 * axis], wall[2 * axis + 1], 1e-6 * total);
}

TEST(Compaction, StressAndStrainControlAgree)
{
  const Prepared &P = prepared();
  SpherePack stress = P.pack;
  // Newton first: both solves then converge to the minimum nearest to their (equal) starts. FIRE
  // first may coast into a neighbouring minimum (2e-10 m away here, with forces 4e-4 N apart):
  // an equally valid equilibrium, but not what this test compares.
  EquilibriumParameters settings;
  settings.newton_budget = 8;
  QuasiStaticEquilibrium eq(P.law, settings);
  const EquilibriumReport rs = eq.solve_stress_controlled(stress, P.memory, 60e6);
  // Strain control at the box side stress control found, from the affinely scaled start.
  SpherePack strain = P.pack;
  const double s = rs.box[0] / strain.box[0];
  for (auto &x : strain.position) x *= s;
  strain.box.setConstant(rs.box[0]);
  const EquilibriumReport re = eq.solve_strain_controlled(strain, P.memory);
  std::cout << rs.describe() << "\n" << re.describe() << "\n";
  EXPECT_NEAR(re.pressure, 60e6, 1e-5 * 60e6);
  double dx = 0.;
  for (std::size_t i = 0; i < stress.size(); ++i) dx = std::max(dx, (stress.position[i] - strain.position[i]).norm());
  EXPECT_LT(dx, 1e-10);  // m; rattlers excepted there would be none in a jammed pack at 60 MPa
}

TEST(Compaction, BitwiseReproducible)
{
  auto run = []() {
    SpherePack pack = generate_random_pack(small_pack(40, 11));
    ContactMemoryMap memory;
    PreparationParameters ps;
    ps.cycles = 1;
    PackPreparation prep(ps, quartz_law(), EquilibriumParameters());
    prep.run(pack, memory);
    QuasiStaticEquilibrium eq(prep.law_after_preparation(), EquilibriumParameters());
    eq.solve_stress_controlled(pack, memory, 80e6);
    return pack;
  };
  const SpherePack a = run(), b = run();
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.box[0], b.box[0]);
}

TEST(Compaction, GrainSizeScalingLeavesPressureStrainUnchanged)
{
  // Eqs. 5-6: every length times s -> forces times s^2, so at the same p_c the scaled pack
  // has the same porosity and the same strain of the box.
  const Prepared &P = prepared();
  SpherePack a = P.pack, b = P.pack;
  ContactMemoryMap mb = P.memory;
  b.scale(2.);
  mb.scale(2.);
  ContactLaw law_b = P.law;
  law_b.new_contact_flat_radius *= 2.;
  QuasiStaticEquilibrium ea(P.law, EquilibriumParameters()), eb(law_b, EquilibriumParameters());
  ea.solve_stress_controlled(a, P.memory, 80e6);
  eb.solve_stress_controlled(b, mb, 80e6);
  EXPECT_NEAR(b.box[0] / (2. * a.box[0]), 1., 1e-8);
  EXPECT_NEAR(pack_statistics(b, mb, find_contacts(b, mb, law_b)).porosity,
              pack_statistics(a, P.memory, find_contacts(a, P.memory, P.law)).porosity, 1e-8);
}

// The contact law of `Contact law/Model` reaches every contact: Digby's inline path, the same
// law through the interface (bitwise), and Hertz's, which ignores the flats a0 > 0.
TEST(ContactLaws, TheChosenLawGivesEveryContactForce)
{
  const Prepared &P = prepared();
  SpherePack pack = P.pack;
  for (auto &x : pack.position) x *= 0.999;  // every remembered contact loaded
  pack.box *= 0.999;
  const laws::DigbyContactLaw digby_law;
  const laws::HertzContactLaw hertz_law;
  ContactLaw through_interface = P.law, hertz = P.law;
  through_interface.normal = &digby_law;
  hertz.normal = &hertz_law;
  const auto inline_contacts = find_contacts(pack, P.memory, P.law);
  const auto interface_contacts = find_contacts(pack, P.memory, through_interface);
  const auto hertz_contacts = find_contacts(pack, P.memory, hertz);
  ASSERT_EQ(inline_contacts.size(), interface_contacts.size());
  ASSERT_EQ(inline_contacts.size(), hertz_contacts.size());
  std::size_t with_flat = 0;
  for (std::size_t k = 0; k < inline_contacts.size(); ++k)
    {
      const ContactForce &c = inline_contacts[k], &h = hertz_contacts[k];
      EXPECT_EQ(c.state.force, interface_contacts[k].state.force);
      const double approach = c.h0 - c.distance;
      EXPECT_EQ(c.state.force, digby::contact_force(c.E_star, c.r_ij, c.a0, approach));
      EXPECT_EQ(h.state.force, digby::contact_force(c.E_star, c.r_ij, 0., approach));
      if (c.a0 > 0. && approach > 0.)
        {
          ++with_flat;
          EXPECT_LT(h.state.force, c.state.force) << "a flat stiffens a Digby contact";
        }
    }
  EXPECT_GT(with_flat, 50u);
  // The energy minimiser sees the same law.
  PackEnergy digby_energy(P.law, 0.1), hertz_energy(hertz, 0.1);
  digby_energy.rebuild(pack, P.memory);
  hertz_energy.rebuild(pack, P.memory);
  digby_energy.evaluate(pack, true);
  hertz_energy.evaluate(pack, true);
  EXPECT_GT(digby_energy.energy(pack, false, 0.), hertz_energy.energy(pack, false, 0.));
}
