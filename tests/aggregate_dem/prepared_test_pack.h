// A small prepared pack for the tests: n spheres of the default radius distribution, one Hertz
// compress/unload cycle, flats assigned (PackPreparation), and the contact law after it.
#pragma once

#include "../../aggregate_dem/preparation.h"
#include "../../common/material.h"

#include <cstdint>

namespace pscreep_test
{
  struct PreparedTestPack
  {
    pscreep::SpherePack pack;
    pscreep::ContactMemoryMap memory;
    pscreep::ContactLaw law;
    PreparedTestPack(long n_spheres, std::uint64_t seed)
    {
      pscreep::PackSettings s;
      s.n_spheres = n_spheres;
      s.seed = seed;
      pack = pscreep::generate_random_pack(s);
      const pscreep::Material q;
      pscreep::PreparationSettings ps;
      ps.cycles = 1;
      pscreep::PackPreparation prep(ps, {q.contact_modulus_grain_grain(), q.contact_modulus_grain_wall(), 0.},
                                    pscreep::EquilibriumSettings());
      prep.run(pack, memory);
      law = prep.law_after_preparation();
    }
  };
}  // namespace pscreep_test
