// Files of a pack: the prepared pack (HDF5, loadable by later runs), snapshots (HDF5), and
// ParaView files (VTP polydata: spheres as points with radius, coordination and force sum;
// the contact network as lines with N, a, a0; a periodic cell's edges, its spheres wrapped
// into it and the images of those that cross a face).
//
// HDF5 layout of a pack under <group> (SI units in each dataset's `units` attribute):
//   radius (n), position (n x 3), box_side (1 for a cube, else L_x L_y L_z; attribute boundary: walls or periodic)
//   memory/i, memory/j (j >= n: wall j - n), memory/a0_reference, memory/h0_reference, memory/dissolved
// and, in a snapshot, contacts/i, contacts/j, contacts/a0, contacts/a, contacts/N.
#pragma once

#include "contacts.h"

#include "../common/hdf5_file.h"

#include <string>
#include <vector>

namespace pscreep::aggregate_dem
{
  /// The attribute "format" of a prepared pack file.
  inline const char *prepared_pack_format() { return "pscreep prepared pack 1"; }

  void write_pack(HDF5File &h5, const std::string &group, const SpherePack &pack, const ContactMemoryMap &memory);
  void write_contacts(HDF5File &h5, const std::string &group, const std::vector<ContactForce> &contacts);
  /// Reads a pack written by write_pack; throws InputError naming `what` if anything is
  /// missing, inconsistent or non-physical (corrupt or incompatible file).
  void read_pack(const HDF5File &h5, const std::string &group, const std::string &what, SpherePack &pack,
                 ContactMemoryMap &memory);
  /// A prepared pack file: checks the format attribute, then read_pack("/pack").
  void read_prepared_pack(const std::string &path, SpherePack &pack, ContactMemoryMap &memory);

  void write_vtp_spheres(const std::string &path, const SpherePack &pack, const std::vector<ContactForce> &contacts);
  void write_vtp_contacts(const std::string &path, const SpherePack &pack, const std::vector<ContactForce> &contacts);
  /// The edges of the cell [0, L]^3.
  void write_vtp_cell(const std::string &path, const SpherePack &pack);
  /// Centre i wrapped into [0, L)^3 in a periodic cell (as it is in a box).
  Eigen::Vector3d wrapped_position(const SpherePack &pack, unsigned int i);
}  // namespace pscreep::aggregate_dem
