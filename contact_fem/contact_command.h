// `pscreep contact <file.prm>`: the finite-element grain contact, in two modes:
//   elastic    one load or a table of loads N -> a, approach, max and mean stress (part 1);
//   evolution  pressure-solution evolution of the contact at constant N (part 2).
#pragma once

#include "../common/command.h"

#include <memory>

namespace pscreep::contact_fem
{
  std::unique_ptr<Command> make_contact_command();
}  // namespace pscreep::contact_fem
