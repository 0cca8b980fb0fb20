// `pscreep aggregate <file.prm>`: sphere packs (preparation, dry compaction) and their
// pressure-solution creep. Sections: Aggregate, Pack, Equilibrium, Preparation, Compaction,
// Creep, Output, Rate law, Material.
#pragma once

#include "../common/command.h"

#include <memory>

namespace pscreep
{
  std::unique_ptr<Command> make_aggregate_command();
}
