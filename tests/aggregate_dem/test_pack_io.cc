// The prepared pack file: write, read back bitwise, grain-size scaling, and corrupt or
// incompatible files rejected with InputError.
#include "../../aggregate_dem/pack_io.h"
#include "../../aggregate_dem/pack_statistics.h"
#include "../../common/hdf5_checksum.h"
#include "../../common/input_error.h"
#include "../../common/material.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace pscreep;
using namespace pscreep::aggregate_dem;

namespace
{
  // A small pack with a few remembered contacts (flats and dissolution set by hand).
  void small_pack(SpherePack &pack, ContactMemoryMap &memory)
  {
    PackParameters s;
    s.n_spheres = 20;
    pack = generate_random_pack(s);
    memory = ContactMemoryMap(pack.size());
    memory.remember(pack, 0, 1, 1e-6, pack.radius[0] + pack.radius[1] - 1e-8);
    memory.remember(pack, 2, pack.size() + 3, 2e-6, pack.radius[2] - 1e-8);
    memory.set_dissolved(pack, {1e-7, 2e-7});
  }

  void write(const std::string &path, const SpherePack &pack, const ContactMemoryMap &memory,
             const std::string &format = prepared_pack_format())
  {
    {
      HDF5File h5(path, HDF5File::Mode::create);
      h5.write_attribute("/", "format", format);
      write_pack(h5, "/pack", pack, memory);
    }
    add_hdf5_content_checksum(path);  // as RunDirectory::write_results does
  }
}  // namespace

TEST(PreparedPackFile, RoundTripIsBitwise)
{
  SpherePack pack, back;
  ContactMemoryMap memory, mback;
  small_pack(pack, memory);
  write("roundtrip.h5", pack, memory);
  read_prepared_pack("roundtrip.h5", back, mback);
  EXPECT_EQ(back.radius, pack.radius);
  EXPECT_EQ(back.position, pack.position);
  EXPECT_EQ(back.box[0], pack.box[0]);
  ASSERT_EQ(mback.size(), 2u);
  EXPECT_EQ(mback.dissolved(), memory.dissolved());
  EXPECT_EQ(mback.find(0, 1)->a0, memory.find(0, 1)->a0);
  EXPECT_EQ(mback.find(2, pack.size() + 3)->h0, memory.find(2, pack.size() + 3)->h0);
  // The dissolved volume follows the exact caps.
  EXPECT_LT(solid_volume(back, mback), back.sphere_volume());
}

TEST(PreparedPackFile, GrainSizeScaling)
{
  SpherePack pack;
  ContactMemoryMap memory;
  small_pack(pack, memory);
  SpherePack scaled = pack;
  ContactMemoryMap ms = memory;
  scaled.scale(2.);
  ms.scale(2.);
  EXPECT_DOUBLE_EQ(scaled.box[0], 2. * pack.box[0]);
  EXPECT_DOUBLE_EQ(ms.find(0, 1)->a0, 2. * memory.find(0, 1)->a0);
  // Porosity is scale-free.
  EXPECT_NEAR(1. - solid_volume(scaled, ms) / std::pow(scaled.box[0], 3),
              1. - solid_volume(pack, memory) / std::pow(pack.box[0], 3), 1e-14);
}

TEST(PreparedPackFile, CorruptOrIncompatibleFilesAreInputErrors)
{
  SpherePack pack, back;
  ContactMemoryMap memory, mback;
  small_pack(pack, memory);
  EXPECT_THROW(read_prepared_pack("does_not_exist.h5", back, mback), InputError);
  {
    std::ofstream("garbage.h5") << "not an HDF5 file";
  }
  EXPECT_THROW(read_prepared_pack("garbage.h5", back, mback), InputError);
  write("wrong_format.h5", pack, memory, "pscreep prepared pack 0");
  EXPECT_THROW(read_prepared_pack("wrong_format.h5", back, mback), InputError);
  SpherePack bad = pack;
  bad.radius[3] = -1e-6;
  write("bad_radius.h5", bad, ContactMemoryMap(bad.size()));
  EXPECT_THROW(read_prepared_pack("bad_radius.h5", back, mback), InputError);
  {
    HDF5File h5("missing_memory.h5", HDF5File::Mode::create);
    h5.write_attribute("/", "format", prepared_pack_format());
    h5.write("/pack/radius", pack.radius, "m");
  }
  add_hdf5_content_checksum("missing_memory.h5");
  EXPECT_THROW(read_prepared_pack("missing_memory.h5", back, mback), InputError);
  // A pack without its content checksum (not written by pscreep, or damaged) is refused.
  {
    HDF5File h5("no_checksum.h5", HDF5File::Mode::create);
    h5.write_attribute("/", "format", prepared_pack_format());
    write_pack(h5, "/pack", pack, memory);
  }
  EXPECT_THROW(read_prepared_pack("no_checksum.h5", back, mback), InputError);
}
