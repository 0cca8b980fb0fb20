// `pscreep aggregate <file.prm>`: sphere packs (preparation, dry compaction) and their
// pressure-solution creep. Sections: Aggregate, Pack, Equilibrium, Preparation, Compaction,
// Creep, Output, Rate law, Material.
#pragma once

#include "../common/command.h"

#include <memory>

namespace pscreep::aggregate_dem
{
  /// `over_the_ranks`: under mpirun the command spreads one pack over all ranks (the
  /// top-level command); false for a run that is one of many on one rank (a study's runs).
  std::unique_ptr<Command> make_aggregate_command(bool over_the_ranks = true);
}  // namespace pscreep::aggregate_dem
