#include "cap_flat_geometry.h"

PSCREEP_REGISTER_FLAT_GEOMETRY(CapFlatGeometry, "cap",
                                  "the truncated spheres: a0 is the circle of the undissolved spheres at h0")
