#include "test_directory.h"

#include <deal.II/base/mpi.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <vector>

namespace fs = std::filesystem;

namespace pscreep_test
{
  namespace
  {
    bool is_rank_zero(bool collective)
    {
      return !collective || dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
    }

    std::string make_directory(const char *argv0)
    {
      const char *tmp = std::getenv("TMPDIR");
      const std::string program = fs::path(argv0 ? argv0 : "test").filename().string();
      std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/pscreep-" + program + "-XXXXXX";
      std::vector<char> buffer(pattern.begin(), pattern.end());
      buffer.push_back('\0');
      if (!mkdtemp(buffer.data())) throw std::runtime_error("cannot create a test directory like " + pattern);
      return buffer.data();
    }
  }  // namespace

  TemporaryWorkingDirectory::TemporaryWorkingDirectory(const char *argv0, bool collective)
      : previous_(fs::current_path().string()), collective_(collective)
  {
    if (is_rank_zero(collective)) path_ = make_directory(argv0);
    if (collective) path_ = dealii::Utilities::MPI::broadcast(MPI_COMM_WORLD, path_, 0);
    fs::current_path(path_);
  }

  void TemporaryWorkingDirectory::finish(bool passed)
  {
    if (collective_) passed = dealii::Utilities::MPI::min(passed ? 1 : 0, MPI_COMM_WORLD) == 1;
    fs::current_path(previous_);
    if (collective_) MPI_Barrier(MPI_COMM_WORLD);
    if (!is_rank_zero(collective_)) return;
    if (passed && !std::getenv("PSCREEP_KEEP_TEST_DIRECTORY"))
      {
        std::error_code ec;
        fs::remove_all(path_, ec);
      }
    else std::cerr << "test outputs kept in " << path_ << "\n";
  }
}  // namespace pscreep_test
