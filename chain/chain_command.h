// `pscreep chain <input.prm>`: creep of the 1-D grain chain (see docs/chain.md).
#pragma once

#include "../common/command.h"

namespace pscreep::chain
{
  std::unique_ptr<Command> make_chain_command();
}  // namespace pscreep::chain
