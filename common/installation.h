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

  enum class ScriptRun
  {
    done,
    not_installed,  // no share/pscreep/<script> next to the executable
    failed          // python3 or one of its modules is missing, or the script failed
  };

  /// Runs the installed python script share/pscreep/<script> on `directory`, its output on
  /// stderr. Debian's python3 first: it has the numpy, h5py and matplotlib that
  /// scripts/install_dependencies.sh installs, and a python3 earlier on PATH (pyenv, conda) may
  /// not. numpy's OpenBLAS gets one thread unless OPENBLAS_NUM_THREADS is set: otherwise its
  /// idle workers spin for about 40 % of a plotting script's CPU time.
  ScriptRun run_installed_script(const std::string &script, const std::string &directory);
}  // namespace pscreep
