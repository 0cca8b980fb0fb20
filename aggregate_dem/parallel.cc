#include "parallel.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/multithread_info.h>
#include <deal.II/base/numbers.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace pscreep::aggregate_dem
{
  void set_thread_count(unsigned int n)
  {
    // deal.II owns TBB's process-wide limit (a tbb::global_control; when several exist, TBB
    // takes the smallest). pscreep's main sets it to one thread per MPI rank, so a limit of our
    // own could only lower it: raise it through deal.II instead.
    // 0: all cores, but one thread per rank when several MPI ranks share the machine (a study
    // under mpirun): more threads than cores made the runs slower, not faster.
    const bool ranks =
      dealii::Utilities::MPI::job_supports_mpi() && dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) > 1;
    if (n == 0 && ranks) n = 1;
    dealii::MultithreadInfo::set_thread_limit(n > 0 ? n : dealii::numbers::invalid_unsigned_int);
  }

  unsigned int thread_count()
  {
    return dealii::MultithreadInfo::n_threads();  // the limit TBB actually works under
  }

  void parallel_for(std::size_t n, std::size_t grain, const std::function<void(std::size_t, std::size_t)> &f)
  {
    if (n < 2 * grain || thread_count() == 1)
      {
        if (n > 0) f(0, n);
        return;
      }
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                      [&](const tbb::blocked_range<std::size_t> &r) { f(r.begin(), r.end()); });
  }

  void parallel_chunks(std::size_t n, std::size_t grain,
                       const std::function<void(std::size_t, std::size_t, std::size_t)> &f)
  {
    const std::size_t chunks = chunk_count(n, grain);
    auto run = [&](std::size_t c) { f(c, c * grain, std::min(n, (c + 1) * grain)); };
    if (chunks < 2 || thread_count() == 1)
      {
        for (std::size_t c = 0; c < chunks; ++c) run(c);
        return;
      }
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1), [&](const tbb::blocked_range<std::size_t> &r) {
      for (std::size_t c = r.begin(); c < r.end(); ++c) run(c);
    });
  }
}  // namespace pscreep::aggregate_dem
