// A simple cubic lattice of m^3 equal spheres in a fitting box: by symmetry every grain-grain
// contact carries the same force N_gg = N_gw (force balance along each row), so the state
// follows from one scalar equation solved here by bisection with the Digby law of the
// physics core. Checked under strain control (L given) and stress control (p_c given), for
// Hertz contacts (a0 = 0) and for remembered flats a0 > 0 (Digby); and on the oedometric and
// triaxial loading paths, whose rows are independent on the lattice.
#include "../../aggregate_dem/equilibrium.h"
#include "../../aggregate_dem/loading_path.h"
#include "../../aggregate_dem/pack_statistics.h"
#include "../../common/cap_geometry.h"
#include "../../common/material.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <tuple>

using namespace pscreep;
using namespace pscreep::aggregate_dem;

namespace
{
  constexpr unsigned int m = 3;
  constexpr double r = 40e-6;

  double bisect(const std::function<double(double)> &f, double lo, double hi)
  {
    for (int it = 0; it < 200; ++it)
      {
        const double mid = 0.5 * (lo + hi);
        ((f(lo) > 0.) == (f(mid) > 0.) ? lo : hi) = mid;
      }
    return 0.5 * (lo + hi);
  }

  struct Lattice
  {
    SpherePack pack;
    ContactMemoryMap memory;
    ContactLaw law;
    double a0_gg = 0., a0_gw = 0.;  // flats of the remembered contacts
    double h0_gg = 2. * r, h0_gw = r;

    // Slightly perturbed positions, so the solver has to work (symmetry is restored at the solution).
    Lattice(double L, double a0gg, double a0gw) : memory(m * m * m), a0_gg(a0gg), a0_gw(a0gw)
    {
      const Material q;
      law.E_grain_grain = q.contact_modulus_grain_grain();
      law.E_grain_wall = q.contact_modulus_grain_wall();
      h0_gg = cap_geometry::centre_distance_grain_grain(r, r, a0_gg);
      h0_gw = cap_geometry::centre_distance_grain_wall(r, a0_gw);
      pack.box.setConstant(L);
      const double spacing = L / m;
      for (unsigned int a = 0; a < m; ++a)
        for (unsigned int b = 0; b < m; ++b)
          for (unsigned int c = 0; c < m; ++c)
            {
              pack.radius.push_back(r);
              const double jiggle = 1e-8 * std::sin(7. * a + 3. * b + c);
              pack.position.emplace_back(spacing * (a + 0.5) + jiggle, spacing * (b + 0.5) - jiggle,
                                         spacing * (c + 0.5) + 0.5 * jiggle);
            }
      memory = ContactMemoryMap(pack.size());
      for (const ContactForce &c : find_contacts(pack, memory, law))
        memory.remember(pack, c.i, c.j, c.j >= pack.size() ? a0_gw : a0_gg, c.j >= pack.size() ? h0_gw : h0_gg);
    }

    double N_gg(double d) const { return digby::contact_force(law.E_grain_grain, r, a0_gg, h0_gg - d); }
    double N_gw(double h) const { return digby::contact_force(law.E_grain_wall, 2. * r, a0_gw, h0_gw - h); }
    // Spacing d in a box L: 2 h + (m - 1) d = L with N_gg(d) = N_gw(h).
    double spacing(double L) const
    {
      return bisect([&](double d) { return N_gg(d) - N_gw(0.5 * (L - (m - 1) * d)); }, 1.9 * r, 2. * r);
    }
  };

  void expect_lattice_state(const SpherePack &pack, const ContactMemoryMap &memory, const ContactLaw &law, double d,
                            double N)
  {
    const auto contacts = find_contacts(pack, memory, law);
    ASSERT_EQ(contacts.size(), 3u * m * m * (m - 1) + 6u * m * m);
    for (const ContactForce &c : contacts)
      {
        // The solver guarantees 1e-6 N per sphere, i.e. positions to ~1e-6 N / (E* a) ~ 1e-11 m.
        EXPECT_NEAR(c.state.force, N, 2e-6);
        if (c.j < pack.size())
          {
            EXPECT_NEAR(c.distance, d, 1e-11);
          }
      }
    const PackStatistics s = pack_statistics(pack, memory, contacts);
    const double L = pack.box[0];
    // Wall forces are exact to the force tolerance of the contacts on a face.
    const double p_tol = m * m * 2e-6 / (L * L);
    EXPECT_NEAR(s.pressure, m * m * N / (L * L), p_tol);
    EXPECT_NEAR(s.p_x, s.p_z, p_tol);
    EXPECT_NEAR(s.porosity, 1. - m * m * m * 4. / 3. * pi * r * r * r / (L * L * L), 1e-12);
    EXPECT_EQ(s.n_rattlers, 0u);
    EXPECT_DOUBLE_EQ(s.coordination, 6.);
  }
}  // namespace

// (a0 grain-grain, a0 grain-wall), and the solver: a linear solver name, or "fire" for FIRE
// alone down to the force tolerance (handover 0: Newton has nothing left to do).
class LatticeTest : public ::testing::TestWithParam<std::tuple<std::pair<double, double>, std::string>>
{
protected:
  EquilibriumParameters settings() const
  {
    EquilibriumParameters s;
    const std::string solver = std::get<1>(GetParam());
    if (solver == "fire")
      {
        s.newton_budget = 0;  // FIRE first ...
        s.handover = 0.;      // ... all the way to the force tolerance
      }
    else
      {
        s.relaxation = false;  // Newton alone, with this linear solver
        s.linear_solver.method = solver;
      }
    return s;
  }
  void expect_solver_used(const EquilibriumReport &rep) const
  {
    if (std::get<1>(GetParam()) == "fire")
      {
        EXPECT_EQ(rep.iterations, 0u);
        EXPECT_GT(rep.relaxation_iterations, 0u);
      }
    else EXPECT_GT(rep.iterations, 0u);
  }
};

TEST_P(LatticeTest, StrainControl)
{
  const auto [a0gg, a0gw] = std::get<0>(GetParam());
  const double L = m * 2. * r * (1. - 6e-3);  // 0.6 % strain from touching full spheres
  Lattice lat(L, a0gg, a0gw);
  lat.pack.box.setConstant(L);
  QuasiStaticEquilibrium eq(lat.law, settings());
  const EquilibriumReport rep = eq.solve_strain_controlled(lat.pack, lat.memory);
  std::cout << rep.describe() << "\n";
  expect_solver_used(rep);
  EXPECT_LE(rep.max_unbalanced_force, 1e-6);
  const double d = lat.spacing(L);
  const double N = lat.N_gg(d);
  std::cout << "hand solution: spacing " << d << " m, N = " << N << " N\n";
  EXPECT_GT(N, 1e-3);  // a loaded state
  expect_lattice_state(lat.pack, lat.memory, lat.law, d, N);
}

TEST_P(LatticeTest, StressControl)
{
  const auto [a0gg, a0gw] = std::get<0>(GetParam());
  const double p_c = 80e6;
  Lattice lat(m * 2. * r * (1. - 1e-3), a0gg, a0gw);
  QuasiStaticEquilibrium eq(lat.law, settings());
  const EquilibriumReport rep = eq.solve_stress_controlled(lat.pack, lat.memory, p_c);
  std::cout << rep.describe() << "\n";
  expect_solver_used(rep);
  EXPECT_LE(rep.max_unbalanced_force, 1e-6);
  EXPECT_LE(rep.box_force_residual, 1e-6);
  EXPECT_LT(rep.pressure_error, 1e-6);
  // Hand solution: the box side L at which m^2 N(L) / L^2 = p_c.
  const double L = bisect([&](double side) { return m * m * lat.N_gg(lat.spacing(side)) / (side * side) - p_c; },
                          m * 2. * r * 0.97, m * 2. * r);
  std::cout << "hand solution: L = " << L << " m\n";
  EXPECT_NEAR(lat.pack.box[0], L, 1e-11);
  const double d = lat.spacing(L);
  expect_lattice_state(lat.pack, lat.memory, lat.law, d, lat.N_gg(d));
}

INSTANTIATE_TEST_SUITE_P(HertzAndDigby, LatticeTest,
                         ::testing::Combine(::testing::Values(std::make_pair(0., 0.), std::make_pair(3e-6, 6e-6)),
                                            ::testing::Values("cholmod", "ldlt", "pcg", "fire")));

// The loading paths on the lattice, whose rows are independent: on the oedometric path the
// lateral rows keep the force of the held spacing and the axial rows carry sigma_v over the
// face L_x L_y; on the triaxial path with R = 1 the lattice stays a cube, the isostatic state.
class LatticePathTest : public ::testing::TestWithParam<std::pair<double, double>>
{
};

TEST_P(LatticePathTest, OedometricPathFollowsTheRows)
{
  const auto [a0gg, a0gw] = GetParam();
  const double sigma_v = 80e6, L_h = m * 2. * r * (1. - 6e-3);  // every lateral row loaded, flats or not
  Lattice lat(L_h, a0gg, a0gw);
  QuasiStaticEquilibrium eq(lat.law, EquilibriumParameters());
  eq.set_box_axes(BoxAxes(0., 0., 1.));
  const EquilibriumReport rep = eq.solve_stress_controlled(lat.pack, lat.memory, sigma_v);
  std::cout << rep.describe() << "\n";
  EXPECT_EQ(lat.pack.box[0], L_h);
  EXPECT_EQ(lat.pack.box[1], L_h);
  // Hand solution: L_z with m^2 N(spacing(L_z)) = sigma_v L_h^2; the lateral rows at spacing(L_h).
  const double L_z = bisect([&](double Lz) { return m * m * lat.N_gg(lat.spacing(Lz)) - sigma_v * L_h * L_h; },
                            m * 2. * r * 0.97, m * 2. * r);
  const double N_h = lat.N_gg(lat.spacing(L_h)), N_v = lat.N_gg(lat.spacing(L_z));
  std::cout << "hand solution: L_z = " << L_z << " m, N lateral " << N_h << " N, axial " << N_v << " N\n";
  EXPECT_NEAR(lat.pack.box[2], L_z, 1e-11);
  const double p_tol = m * m * 2e-6 / (L_h * L_z);
  EXPECT_NEAR(rep.axis_stress[2], sigma_v, p_tol);
  EXPECT_NEAR(rep.axis_stress[0], m * m * N_h / (L_h * L_z), p_tol);
  EXPECT_NEAR(rep.axis_stress[1], m * m * N_h / (L_h * L_z), p_tol);
  const PackStatistics s = pack_statistics(lat.pack, lat.memory, find_contacts(lat.pack, lat.memory, lat.law));
  EXPECT_NEAR(s.p_x, rep.axis_stress[0], p_tol);
  EXPECT_NEAR(s.p_z, sigma_v, p_tol);
  EXPECT_NEAR(s.porosity, 1. - m * m * m * 4. / 3. * pi * r * r * r / (L_h * L_h * L_z), 1e-10);
}

TEST_P(LatticePathTest, TriaxialPathWithEqualStressesIsTheIsostaticCube)
{
  const auto [a0gg, a0gw] = GetParam();
  const double p = 80e6;
  Lattice iso(m * 2. * r * (1. - 1e-3), a0gg, a0gw), tri = iso;
  QuasiStaticEquilibrium eq_iso(iso.law, EquilibriumParameters()), eq_tri(tri.law, EquilibriumParameters());
  eq_iso.solve_stress_controlled(iso.pack, iso.memory, p);
  LoadingParameters path;
  path.path = LoadingPath::triaxial;
  eq_tri.set_box_axes(path.stress_axes());
  const EquilibriumReport rep = stress_controlled_on_path(path, eq_tri, tri.pack, tri.memory, p);
  for (int a = 0; a < 3; ++a)
    {
      EXPECT_NEAR(tri.pack.box[a], iso.pack.box[0], 1e-11) << a;
      EXPECT_NEAR(rep.axis_stress[a], p, 1e-6 * p) << a;
    }
}

INSTANTIATE_TEST_SUITE_P(HertzAndDigby, LatticePathTest,
                         ::testing::Values(std::make_pair(0., 0.), std::make_pair(3e-6, 6e-6)));
