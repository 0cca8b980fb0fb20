// Mirror tiling of a pack in its box (docs/aggregate_dem.md, "Mirror tiling").
//
// The six walls are rigid, flat and frictionless, and for frictionless Digby contact such a
// wall is a symmetry plane: a grain pressed into a wall by the approach dh (modulus
// 2 E_Y/(1 - nu^2), r_ij = 2 r) carries exactly the force and contact radius of that grain
// pressed against its own mirror image by the approach 2 dh (E_Y/(1 - nu^2), r_ij = r), with
// the same flat a0 (the cap geometry gives h0_pair = 2 h0_wall). So the pack reflected k times
// along each axis (copy m of an axis mirrored when m is odd) is a pack of k^3 n spheres in a box
// of side k L in exactly the state of the original: every sphere carries the mirrored forces,
// the walls the same pressure. Wall contacts on an interior face become the grain-grain
// contacts of the mirror pairs; those on the outer faces stay wall contacts.
//
// A periodic cell is tiled by translated copies instead: the k^3 copies form a periodic cell of
// side k L in the same state, and a pair through image shift s joins sphere i of copy m to
// sphere j of copy m + s (modulo k).
#pragma once

#include "contacts.h"

namespace pscreep::aggregate_dem
{
  struct MirrorTilingReport
  {
    unsigned int copies_per_axis = 1;
    unsigned int interior_wall_memories = 0;  // wall memories that became mirror-pair memories
  };

  /// The k x k x k mirror tiling of (pack, memory) into (tiled, tiled_memory). Copy
  /// (m_x, m_y, m_z) holds sphere i at index mirror_tiling_index(...). Throws InputError for
  /// k < 1, a pack without contact memories, or a tiling whose indices do not fit the keys.
  MirrorTilingReport mirror_tiling(const SpherePack &pack, const ContactMemoryMap &memory, unsigned int k,
                                   SpherePack &tiled, ContactMemoryMap &tiled_memory);

  /// Index in the tiling of sphere i of copy (m_x, m_y, m_z), for n spheres per copy.
  inline unsigned int mirror_tiling_index(unsigned int n, unsigned int k, unsigned int mx, unsigned int my,
                                          unsigned int mz, unsigned int i)
  {
    return ((mz * k + my) * k + mx) * n + i;
  }
}  // namespace pscreep::aggregate_dem
