// The periodic cell (Pack/Boundary = periodic): a pair through a face is the same contact as
// inside; the energy's derivatives in x and in the cell side L agree with finite differences
// (the pairs through the faces carry the L terms); a translated cell has the same equilibrium;
// the contact virial equals the wall force per area of a walled pack at equilibrium and the
// confining pressure of a periodic one; translated copies tile a periodic equilibrium; the
// file keeps the boundary.
#include "../../aggregate_dem/mirror_tiling.h"
#include "../../aggregate_dem/pack_io.h"
#include "../../aggregate_dem/pack_statistics.h"
#include "../../common/input_error.h"
#include "box_derivative_check.h"
#include "prepared_test_pack.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace pscreep;
using namespace pscreep::aggregate_dem;

namespace
{
  constexpr double p_c = 40e6, r = 40e-6;

  ContactLaw hertz()
  {
    const Material q;
    return {q.contact_modulus_grain_grain(), q.contact_modulus_grain_wall(), 0.};
  }

  SpherePack two_spheres(bool periodic, double x0, double x1, double L)
  {
    SpherePack p;
    p.boundary = periodic ? Boundary::periodic : Boundary::walls;
    p.box.setConstant(L);
    p.radius = {r, 0.9 * r};
    p.position = {Eigen::Vector3d(x0, 0.5 * L, 0.52 * L), Eigen::Vector3d(x1, 0.5 * L + 0.1 * r, 0.52 * L)};
    return p;
  }

  // A prepared 80-sphere periodic cell compacted tightly to p_c.
  struct LoadedCell : pscreep_test::PreparedTestPack
  {
    LoadedCell() : PreparedTestPack(80, 3, Boundary::periodic)
    {
      EquilibriumParameters tight;
      tight.force_tolerance = 1e-9;
      QuasiStaticEquilibrium eq(law, tight);
      report = eq.solve_stress_controlled(pack, memory, p_c);
    }
    EquilibriumReport report;
  };
  const LoadedCell &loaded()
  {
    static const LoadedCell l;
    return l;
  }
}  // namespace

TEST(Periodic, APairThroughAFaceHasTheForceOfThePairInside)
{
  const double L = 12. * r, gap = 1.85 * r;  // centre distance < r + 0.9 r: in contact
  const SpherePack inside = two_spheres(false, 0.3 * L, 0.3 * L + gap, L);
  const SpherePack across = two_spheres(true, 0.2 * r, 0.2 * r - gap + L, L);  // j behind the x = 0 face
  ContactMemoryMap m_in(2), m_across(2);
  const auto c_in = find_contacts(inside, m_in, hertz()), c_across = find_contacts(across, m_across, hertz());
  ASSERT_EQ(c_in.size(), 1u);
  ASSERT_EQ(c_across.size(), 1u);
  EXPECT_NEAR(c_across[0].state.force, c_in[0].state.force, 1e-12 * c_in[0].state.force);
  EXPECT_NEAR(c_across[0].distance, c_in[0].distance, 1e-15 * L);
  EXPECT_NEAR(c_across[0].normal.x(), -1. * c_in[0].normal.x(), 1e-12);  // i now sees j on its -x side
  EXPECT_EQ(across.image_shift(0, 1), Eigen::Vector3d(-1., 0., 0.));
  // A walled box of the same positions has no such contact.
  SpherePack walled = across;
  walled.boundary = Boundary::walls;
  for (const ContactForce &c : find_contacts(walled, m_across, hertz())) EXPECT_GE(c.j, 2u);
}

TEST(Periodic, GradientAndHessianInTheCellSideMatchFiniteDifferences)
{
  // The loaded cell squeezed by 0.1 % off equilibrium: many pairs cross the faces.
  SpherePack pack = loaded().pack;
  pack.strain_affinely(0.999);
  const ContactMemoryMap &memory = loaded().memory;
  PackEnergy energy(loaded().law, 0.3);
  energy.rebuild(pack, memory);
  unsigned int crossing = 0;
  for (const auto &c : energy.candidates()) crossing += c.crossing;
  ASSERT_GT(crossing, 10u);
  pscreep_test::expect_box_row_matches_differences(energy, pack, p_c, "cell side");
}

TEST(Periodic, ATranslatedCellHasTheSameEquilibrium)
{
  const LoadedCell &l = loaded();
  SpherePack moved = l.pack;
  const Eigen::Vector3d t(0.37, -0.21, 0.55);
  for (auto &x : moved.position)
    {
      x += t * moved.box[0];
      for (int c = 0; c < 3; ++c) x[c] -= moved.box[0] * std::floor(x[c] / moved.box[0]);
    }
  EquilibriumParameters tight;
  tight.force_tolerance = 1e-9;
  QuasiStaticEquilibrium eq(l.law, tight);
  const EquilibriumReport rep = eq.solve_stress_controlled(moved, l.memory, p_c);
  ASSERT_LE(rep.max_unbalanced_force, 1e-9);  // (an unconverged solve throws)
  EXPECT_NEAR(moved.box[0], l.pack.box[0], 1e-9 * l.pack.box[0]);
  const auto a = pack_statistics(l.pack, l.memory, find_contacts(l.pack, l.memory, l.law));
  const auto b = pack_statistics(moved, l.memory, find_contacts(moved, l.memory, l.law));
  EXPECT_EQ(a.n_contacts, b.n_contacts);
  EXPECT_NEAR(a.porosity, b.porosity, 1e-9);
  EXPECT_NEAR(a.N_all.mean, b.N_all.mean, 1e-6 * a.N_all.mean);
  EXPECT_NEAR(a.p_z, b.p_z, 1e-6 * p_c);
}

TEST(Periodic, TheVirialIsTheConfiningPressureOfACellAndTheWallStressOfABox)
{
  const LoadedCell &cell = loaded();
  ASSERT_LE(cell.report.max_unbalanced_force, 1e-9);
  const auto s = pack_statistics(cell.pack, cell.memory, find_contacts(cell.pack, cell.memory, cell.law));
  EXPECT_EQ(s.n_grain_wall, 0u);
  EXPECT_NEAR(s.pressure, p_c, 1e-6 * p_c);
  EXPECT_NEAR(cell.report.pressure, p_c, 1e-6 * p_c);
  // A walled pack at equilibrium: the virial over all its contacts (wall contacts with their
  // centre-to-wall distance) equals the wall force per face area, axis by axis.
  pscreep_test::PreparedTestPack box(80, 3);
  EquilibriumParameters tight;
  tight.force_tolerance = 1e-9;
  QuasiStaticEquilibrium eq(box.law, tight);
  ASSERT_LE(eq.solve_stress_controlled(box.pack, box.memory, p_c).max_unbalanced_force, 1e-9);
  const auto contacts = find_contacts(box.pack, box.memory, box.law);
  const auto w = pack_statistics(box.pack, box.memory, contacts);
  const Eigen::Vector3d virial = virial_stress(contacts, std::pow(box.pack.box[0], 3));
  EXPECT_NEAR(virial[0], w.p_x, 1e-6 * p_c);
  EXPECT_NEAR(virial[1], w.p_y, 1e-6 * p_c);
  EXPECT_NEAR(virial[2], w.p_z, 1e-6 * p_c);
  EXPECT_GT(std::abs(w.p_x - w.p_z), 1e-3 * p_c);  // the axes differ: the test sees each one
}

TEST(Periodic, TranslatedCopiesTileTheCellInTheSameState)
{
  const LoadedCell &l = loaded();
  SpherePack tiled;
  ContactMemoryMap tiled_memory;
  mirror_tiling(l.pack, l.memory, 2, tiled, tiled_memory);
  EXPECT_TRUE(tiled.periodic());
  EXPECT_EQ(tiled_memory.size(), 8 * l.memory.size());
  const auto a = pack_statistics(l.pack, l.memory, find_contacts(l.pack, l.memory, l.law));
  const auto b = pack_statistics(tiled, tiled_memory, find_contacts(tiled, tiled_memory, l.law));
  EXPECT_EQ(b.n_contacts, 8 * a.n_contacts);
  EXPECT_NEAR(b.porosity, a.porosity, 1e-12);
  EXPECT_NEAR(b.N_all.mean, a.N_all.mean, 1e-9 * a.N_all.mean);
  EXPECT_NEAR(b.pressure, a.pressure, 1e-9 * p_c);
}

TEST(Periodic, TheFileKeepsTheBoundaryAndACellTooSmallIsRefused)
{
  const LoadedCell &l = loaded();
  const std::string path = ::testing::TempDir() + "periodic_pack.h5";
  {
    HDF5File h5(path, HDF5File::Mode::create);
    write_pack(h5, "/pack", l.pack, l.memory);
  }
  SpherePack read;
  ContactMemoryMap memory;
  read_pack(HDF5File(path, HDF5File::Mode::read_only), "/pack", "test file", read, memory);
  EXPECT_TRUE(read.periodic());
  EXPECT_EQ(memory.size(), l.memory.size());
  // A wall contact in a periodic cell is a corrupt file.
  ContactMemoryMap with_wall = l.memory;
  with_wall.insert(0, l.pack.size() + 1, l.memory.entries().begin()->second);
  {
    HDF5File h5(path, HDF5File::Mode::create);
    write_pack(h5, "/pack", l.pack, with_wall);
  }
  EXPECT_THROW(read_pack(HDF5File(path, HDF5File::Mode::read_only), "/pack", "test file", read, memory), InputError);
  std::remove(path.c_str());
  PackParameters few;  // too few spheres for a cell are refused before anything runs
  few.boundary = Boundary::periodic;
  few.n_spheres = 12;
  EXPECT_THROW(few.validate(), InputError);
  few.n_spheres = 40;
  EXPECT_NO_THROW(few.validate());
  SpherePack small = two_spheres(true, r, 3. * r, 3.5 * r);
  ContactMemoryMap m(2);
  EXPECT_THROW(find_contacts(small, m, hertz()), InputError);
}
