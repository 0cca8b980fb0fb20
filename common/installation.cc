#include "installation.h"

#include <filesystem>
#include <system_error>

#ifndef PSCREEP_DATA_FROM_BIN
#  define PSCREEP_DATA_FROM_BIN "../share/pscreep"
#endif

namespace pscreep
{
  std::string installed_data_file(const std::string &name)
  {
    namespace fs = std::filesystem;
    std::error_code error;
    const fs::path executable = fs::read_symlink("/proc/self/exe", error);
    if (error) return "";
    const fs::path file = executable.parent_path() / PSCREEP_DATA_FROM_BIN / name;
    return fs::exists(file, error) ? fs::weakly_canonical(file, error).string() : "";
  }
}  // namespace pscreep
