// `pscreep analyze <study dir>`: the constitutive analysis of every creep run under a
// directory (docs/analysis.md).
#pragma once

#include "../common/command.h"

#include <memory>

namespace pscreep
{
  std::unique_ptr<Command> make_analyze_command();
}
