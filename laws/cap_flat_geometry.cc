#include "cap_flat_geometry.h"

namespace pscreep::laws
{
  PSCREEP_REGISTER_FLAT_GEOMETRY(CapFlatGeometry, CapFlatGeometry::registered_name,
                                 "the truncated spheres: a0 is the circle of the undissolved spheres at h0")
}  // namespace pscreep::laws
