// A small prepared pack for the tests: n spheres of the default radius distribution, one Hertz
// compress/unload cycle, flats assigned (PackPreparation), and the contact law after it; in a
// walled box unless asked for a periodic cell.
#pragma once

#include "../../aggregate_dem/preparation.h"
#include "../../common/material.h"

#include <cstdint>

namespace pscreep_test
{
  struct PreparedTestPack
  {
    pscreep::aggregate_dem::SpherePack pack;
    pscreep::aggregate_dem::ContactMemoryMap memory;
    pscreep::aggregate_dem::ContactLaw law;
    PreparedTestPack(long n_spheres, std::uint64_t seed,
                     pscreep::aggregate_dem::Boundary boundary = pscreep::aggregate_dem::Boundary::walls)
    {
      pscreep::aggregate_dem::PackParameters s;
      s.n_spheres = n_spheres;
      s.seed = seed;
      s.boundary = boundary;
      pack = pscreep::aggregate_dem::generate_random_pack(s);
      const pscreep::Material q;
      pscreep::aggregate_dem::PreparationParameters ps;
      ps.cycles = 1;
      pscreep::aggregate_dem::PackPreparation prep(
        ps, {q.contact_modulus_grain_grain(), q.contact_modulus_grain_wall(), 0.},
        pscreep::aggregate_dem::EquilibriumParameters());
      prep.run(pack, memory);
      law = prep.law_after_preparation();
    }
  };
}  // namespace pscreep_test
