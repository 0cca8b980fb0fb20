#include "installation.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

extern char **environ;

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

  ScriptRun run_installed_script(const std::string &script, const std::string &directory)
  {
    const std::string path = installed_data_file(script);
    if (path.empty()) return ScriptRun::not_installed;
    // An argument vector, never a shell: a path holds whatever its user chose (quotes, $(...)).
    const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    std::vector<std::string> args = {python, path, directory};
    std::vector<char *> argv;
    for (std::string &a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::vector<std::string> env_text;
    for (char **e = environ; *e; ++e) env_text.emplace_back(*e);
    if (!std::getenv("OPENBLAS_NUM_THREADS")) env_text.emplace_back("OPENBLAS_NUM_THREADS=1");
    std::vector<char *> env;
    for (std::string &e : env_text) env.push_back(e.data());
    env.push_back(nullptr);
    // The script's stdout goes to our stderr, with its messages.
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, STDERR_FILENO, STDOUT_FILENO);
    std::fflush(stdout);
    std::fflush(stderr);
    pid_t pid = 0;
    const int spawned = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), env.data());
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) return ScriptRun::failed;
    int status = 0;
    while (waitpid(pid, &status, 0) < 0)
      if (errno != EINTR) return ScriptRun::failed;
    return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? ScriptRun::done : ScriptRun::failed;
  }
}  // namespace pscreep
