// Helpers shared by the tests that run the `pscreep` executable end to end: run a command
// line, read files, and snapshot an output directory (to prove a rejected run changed nothing).
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace pscreep_test
{
  struct CliResult
  {
    int status;       // exit status; 128 + n for a signal n; 124 when `timeout` stopped a hang
    std::string err;  // stderr
    std::string out;  // stdout
  };

  inline std::string slurp(const std::string &path)
  {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  /// Runs `pscreep <args>` (through the shell: quote as in a terminal), with `prefix` before
  /// the executable (e.g. "mpirun -np 2 " or "timeout 60 "). `tag` names the files that keep
  /// stdout and stderr, so tests in one directory do not overwrite each other's.
  inline CliResult run_pscreep(const std::string &args, const std::string &prefix = "", const std::string &tag = "cli")
  {
    const std::string err = tag + "_stderr.txt", out = tag + "_stdout.txt";
    const std::string cmd = prefix + std::string(PSCREEP_BINARY) + " " + args + " 2> " + err + " > " + out;
    const int rc = std::system(cmd.c_str());
    const int status = WIFEXITED(rc) ? WEXITSTATUS(rc) : WIFSIGNALED(rc) ? 128 + WTERMSIG(rc) : -1;
    return {status, slurp(err), slurp(out)};
  }

  inline std::string example(const std::string &name) { return std::string(PSCREEP_SOURCE_DIR) + "/examples/" + name; }

  /// Every file below `directory` (relative path -> content).
  inline std::map<std::string, std::string> snapshot(const std::string &directory)
  {
    std::map<std::string, std::string> files;
    std::error_code ec;
    if (!std::filesystem::exists(directory, ec)) return files;
    for (const auto &e : std::filesystem::recursive_directory_iterator(directory, ec))
      if (e.is_regular_file())
        files[std::filesystem::relative(e.path(), directory).string()] = slurp(e.path().string());
    return files;
  }
}  // namespace pscreep_test
