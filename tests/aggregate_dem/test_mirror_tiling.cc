// Mirror tiling of a loaded pack: the k x k x k tiling of an equilibrium is an equilibrium in
// the same state WITHOUT any solve: residuals evaluated directly, the pressure, porosity and
// the force on every sphere of every copy equal the original's, a mirror pair carries the force
// of the wall contact it replaces, and no other contact forms. A wrong modulus, radius or h0
// convention of the wall contacts breaks the pair forces and the balance of the face spheres.
#include "../../aggregate_dem/compaction.h"
#include "../../aggregate_dem/mirror_tiling.h"
#include "../../common/input_error.h"
#include "prepared_test_pack.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace pscreep;
using namespace pscreep::aggregate_dem;

namespace
{
  constexpr double p_c = 40e6;

  // A prepared 60-sphere pack (one cycle) compacted to 40 MPa, tightly (1e-8 N).
  struct Loaded : pscreep_test::PreparedTestPack
  {
    Loaded() : PreparedTestPack(60, 7)
    {
      EquilibriumParameters tight;
      tight.force_tolerance = 1e-8;
      QuasiStaticEquilibrium eq(law, tight);
      eq.solve_stress_controlled(pack, memory, p_c);
    }
  };
  const Loaded &loaded()
  {
    static const Loaded l;
    return l;
  }

  // The stress-controlled residual d(U + p_c L^3)/d(x, L) evaluated at the given state.
  struct Residual
  {
    double sphere = 0., box = 0.;
    Eigen::Vector3d net = Eigen::Vector3d::Zero();  // sum over the spheres
  };
  Residual residual(const SpherePack &pack, const ContactMemoryMap &memory, const ContactLaw &law)
  {
    PackEnergy energy(law, 0.1);
    energy.rebuild(pack, memory);
    energy.evaluate(pack, false);
    Eigen::VectorXd g;
    energy.gradient(pack, true, p_c, g);
    Residual r;
    for (unsigned int i = 0; i < pack.size(); ++i)
      {
        r.sphere = std::max(r.sphere, g.segment<3>(3 * i).norm());
        r.net += g.segment<3>(3 * i);
      }
    r.box = std::abs(g[3 * pack.size()]);
    return r;
  }

  // Sum of the contact forces N on each sphere.
  std::vector<double> force_sums(unsigned int n, const std::vector<ContactForce> &contacts)
  {
    std::vector<double> sum(n, 0.);
    for (const ContactForce &c : contacts)
      {
        sum[c.i] += c.state.force;
        if (c.j < n) sum[c.j] += c.state.force;
      }
    return sum;
  }

  unsigned int count_on_wall(const std::vector<ContactForce> &contacts, unsigned int n, unsigned int w)
  {
    unsigned int count = 0;
    for (const ContactForce &c : contacts) count += c.j == n + w;
    return count;
  }
}  // namespace

TEST(MirrorTiling, TiledEquilibriumIsTheSameStateWithoutASolve)
{
  const Loaded &L = loaded();
  const unsigned int n = L.pack.size();
  const auto contacts = find_contacts(L.pack, L.memory, L.law);
  const PackStatistics s0 = pack_statistics(L.pack, L.memory, contacts);
  const Residual r0 = residual(L.pack, L.memory, L.law);
  const std::vector<double> sums0 = force_sums(n, contacts);
  const double F = p_c * L.pack.box[0] * L.pack.box[0];  // force on one wall
  for (unsigned int k : {2u, 3u})
    {
      SpherePack tiled;
      ContactMemoryMap tm;
      mirror_tiling(L.pack, L.memory, k, tiled, tm);
      ASSERT_EQ(tiled.size(), k * k * k * n);
      const auto tc = find_contacts(tiled, tm, L.law);
      const PackStatistics s = pack_statistics(tiled, tm, tc);
      const Residual r = residual(tiled, tm, L.law);
      std::cout << k << "^3 tiling: max unbalanced force " << r.sphere << " N (original " << r0.sphere
                << "), box residual " << r.box << " N (original " << r0.box << "), p_x/p_y/p_z " << s.p_x << " "
                << s.p_y << " " << s.p_z << " (original " << s0.p_x << " " << s0.p_y << " " << s0.p_z << ")\n";
      // Every sphere balanced as its original (rounding of the positions only), the box with
      // k^2 times the original's residual (k odd; k even: the lower walls on both faces,
      // whose force differs from the upper by the net residual force of the spheres).
      EXPECT_LE(r.sphere, r0.sphere + 1e-12 * F);
      EXPECT_LE(r.sphere, 1e-6);
      EXPECT_LE(r.box, k * k * (r0.box + r0.net.cwiseAbs().sum()) + 1e-12 * F);
      EXPECT_LE(r.box, 1e-6);
      const double p0[3] = {s0.p_x, s0.p_y, s0.p_z}, p[3] = {s.p_x, s.p_y, s.p_z};
      for (int a = 0; a < 3; ++a)
        {
          const double bound = (k % 2 == 1 ? 0. : std::abs(r0.net[a]) / (2. * F)) + 1e-10;
          EXPECT_NEAR(p[a], p0[a], bound * p0[a]) << "axis " << a << ", k = " << k;
        }
      EXPECT_NEAR(s.porosity, s0.porosity, 1e-12);
      // The force on every sphere of every copy is its original's.
      const std::vector<double> sums = force_sums(tiled.size(), tc);
      for (unsigned int t = 0; t < tiled.size(); ++t) ASSERT_NEAR(sums[t], sums0[t % n], 1e-10 * sums0[t % n]) << t;
      // Grain-grain contacts: k^3 copies of the original's, plus one mirror pair per wall
      // contact on an interior face (face f of an axis: the upper walls for f odd, the lower
      // for f even); nothing else touches.
      unsigned int pairs = 0;
      for (unsigned int a = 0; a < 3; ++a)
        for (unsigned int f = 1; f < k; ++f) pairs += k * k * count_on_wall(contacts, n, 2 * a + (f % 2 == 1 ? 1 : 0));
      EXPECT_EQ(s.n_grain_grain, k * k * k * s0.n_grain_grain + pairs);
      EXPECT_GT(pairs, 0u);
    }
}

TEST(MirrorTiling, MirrorPairCarriesTheWallForce)
{
  // With dissolved flats too (the state need not be an equilibrium): Delta u of a wall
  // contact is the pair's Delta u of each grain.
  const Loaded &L = loaded();
  const unsigned int n = L.pack.size();
  for (double du : {0., 3e-9})
    {
      ContactMemoryMap memory = L.memory;
      memory.set_dissolved(L.pack, std::vector<double>(memory.size(), du));
      SpherePack tiled;
      ContactMemoryMap tm;
      mirror_tiling(L.pack, memory, 2, tiled, tm);
      std::map<std::pair<unsigned int, unsigned int>, ContactForce> pairs;
      for (const ContactForce &c : find_contacts(tiled, tm, L.law)) pairs[{c.i, c.j}] = c;
      unsigned int checked = 0;
      for (const ContactForce &c : find_contacts(L.pack, memory, L.law))
        if (c.j == n + 1)  // the upper x wall of copy (0, 0, 0) faces copy (1, 0, 0)
          {
            const auto it = pairs.find({c.i, mirror_tiling_index(n, 2, 1, 0, 0, c.i)});
            ASSERT_NE(it, pairs.end()) << "sphere " << c.i;
            const ContactForce &m = it->second;
            EXPECT_NEAR(m.state.force, c.state.force, 1e-10 * c.state.force);
            EXPECT_NEAR(m.state.radius, c.state.radius, 1e-10 * c.state.radius);
            EXPECT_NEAR(m.a0, c.a0, 1e-12 * c.state.radius);
            EXPECT_NEAR(m.distance, 2. * c.distance, 1e-14 * tiled.box[0]);
            EXPECT_DOUBLE_EQ(m.r_ij, 0.5 * c.r_ij);      // r against 2 r
            EXPECT_DOUBLE_EQ(m.E_star, 0.5 * c.E_star);  // E_Y/(1 - nu^2) against twice that
            ++checked;
          }
      EXPECT_GT(checked, 0u);
      EXPECT_NEAR(1. - solid_volume(tiled, tm) / std::pow(tiled.box[0], 3),
                  1. - solid_volume(L.pack, memory) / std::pow(L.pack.box[0], 3), 1e-12);
    }
}

TEST(MirrorTiling, OneCopyIsThePackAndBadInputIsRefused)
{
  const Loaded &L = loaded();
  SpherePack tiled;
  ContactMemoryMap tm;
  mirror_tiling(L.pack, L.memory, 1, tiled, tm);
  EXPECT_EQ(tiled.position, L.pack.position);
  EXPECT_EQ(tiled.box[0], L.pack.box[0]);
  EXPECT_EQ(tm.size(), L.memory.size());
  EXPECT_THROW(mirror_tiling(L.pack, L.memory, 0, tiled, tm), InputError);
  EXPECT_THROW(mirror_tiling(L.pack, ContactMemoryMap(L.pack.size()), 2, tiled, tm), InputError);
  EXPECT_THROW(mirror_tiling(L.pack, L.memory, 500, tiled, tm), InputError);  // 7.5e9 spheres
}
