// Where the files that pscreep needs at run time (the report's plotting script) are: in
// share/pscreep next to the bin/ directory of the running executable, the same layout in the
// build tree (build/bin, build/share/pscreep) and in an installed tree (cmake --install).
// Nothing refers to the source tree, so an installed pscreep runs anywhere.
#pragma once

#include <string>

namespace pscreep
{
  /// <directory of the executable>/../share/pscreep/<name>; empty if no such file.
  std::string installed_data_file(const std::string &name);
}  // namespace pscreep
