#include "installation.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#ifndef PSCREEP_DATA_FROM_BIN
#define PSCREEP_DATA_FROM_BIN "../share/pscreep"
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

  namespace
  {
    /// `text` as one word for /bin/sh, whatever it holds: in single quotes, each ' as '\''.
    std::string shell_word(const std::string &text)
    {
      std::string word = "'";
      for (char c : text) word += c == '\'' ? std::string("'\\''") : std::string(1, c);
      return word + "'";
    }
  }  // namespace

  ScriptRun run_installed_script(const std::string &script, const std::string &directory)
  {
    const std::string path = installed_data_file(script);
    if (path.empty()) return ScriptRun::not_installed;
    const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    const std::string blas = std::getenv("OPENBLAS_NUM_THREADS") ? "" : "OPENBLAS_NUM_THREADS=1 ";
    const std::string command = blas + python + " " + shell_word(path) + " " + shell_word(directory) + " 1>&2";
    return std::system(command.c_str()) == 0 ? ScriptRun::done : ScriptRun::failed;
  }
}  // namespace pscreep
