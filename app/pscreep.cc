// The pscreep executable: the list of commands (the command registry) and main(). A new
// command is one make_*_command() line here; common/command.h parses the command line.
#include "../aggregate_dem/aggregate_command.h"
#include "../chain/chain_command.h"
#include "../calibration/calibrate_command.h"
#include "../analysis/analyze_command.h"
#include "../study/study_command.h"
#include "../contact_fem/contact_command.h"
#include "../common/blas_threads.h"
#include "../common/command.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/multithread_info.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>

int main(int argc, char **argv)
{
  // Under too small an address-space limit OpenBLAS would wait forever for its buffer; its
  // worker threads may already be waiting, so end at once, without exit handlers that join them.
  if (!pscreep::blas_buffer_fits())
    {
      std::fputs("pscreep: error: the address-space limit (ulimit -v) leaves less than the 256 MB that "
                 "OpenBLAS needs for its buffers (it would wait for them without end): raise the limit\n",
                 stderr);
      std::_Exit(4);
    }
  // Past a file-size limit (ulimit -f) a write then fails (EFBIG) as on a full disk, and the
  // run ends with exit status 4, the directory put back, instead of dying of SIGXFSZ.
  std::signal(SIGXFSZ, SIG_IGN);
  std::vector<std::unique_ptr<pscreep::Command>> commands;
  commands.push_back(pscreep::chain::make_chain_command());
  commands.push_back(pscreep::aggregate_dem::make_aggregate_command());
  commands.push_back(pscreep::contact_fem::make_contact_command());
  commands.push_back(pscreep::calibration::make_calibrate_command());
  commands.push_back(pscreep::calibration::make_report_command());
  commands.push_back(pscreep::analysis::make_analyze_command());
  commands.push_back(pscreep::study::make_study_command());
  // MPI only for commands that use it, or under an MPI launcher: starting it alone costs about
  // 1.5 s of wall time (Open MPI spawns its daemon even for one rank).
  std::optional<dealii::Utilities::MPI::MPI_InitFinalize> mpi;
  if (pscreep::needs_mpi(argc, argv, commands)) mpi.emplace(argc, argv, 1);
  // One thread per rank keeps runs reproducible; the aggregate model raises this with
  // 'Equilibrium/Threads' (its results do not depend on the thread count).
  dealii::MultithreadInfo::set_thread_limit(1);
  // And one BLAS thread (common/blas_threads.h), unless the user asked OpenBLAS for more; this
  // also stops the OpenBLAS workers that would otherwise spin on the other core for 0.1 s of
  // CPU in every run. The aggregate model's CHOLMOD solver holds one thread in any case.
  if (!std::getenv("OPENBLAS_NUM_THREADS")) pscreep::hold_blas_at_one_thread();
  const int status = pscreep::pscreep_main(argc, argv, commands);
  if (status == 4)
    {
      // A write that failed (full disk, file-size limit) can leave an HDF5 file that HDF5's own
      // exit handler then crashes on: end without the library exit handlers.
      mpi.reset();
      std::cout.flush();
      std::fflush(nullptr);
      std::_Exit(status);
    }
  return status;
}
