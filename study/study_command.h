// `pscreep study <file.prm>`: a matrix of creep runs (3-D aggregate and 1-D chains over
// temperature, pressure, film retardation and grain size), each a run of `pscreep aggregate`
// or `pscreep chain` in its own directory, cached, resumable, spread over MPI ranks, then
// analysed by `pscreep analyze` (docs/study.md).
#pragma once

#include "../common/command.h"

#include <memory>

namespace pscreep::study
{
  std::unique_ptr<Command> make_study_command();
}  // namespace pscreep::study
