#include "parallel.h"

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <memory>
#include <thread>

namespace pscreep
{
  namespace
  {
    std::unique_ptr<tbb::global_control> limit;
    unsigned int threads = 0;  // 0: not set, all cores
  }  // namespace

  void set_thread_count(unsigned int n)
  {
    threads = n;
    limit.reset();
    if (n > 0) limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, n);
  }

  unsigned int thread_count()
  {
    return threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
  }

  void parallel_for(std::size_t n, std::size_t grain,
                    const std::function<void(std::size_t, std::size_t)> &f)
  {
    if (n < 2 * grain || thread_count() == 1)
      {
        if (n > 0) f(0, n);
        return;
      }
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                      [&](const tbb::blocked_range<std::size_t> &r) { f(r.begin(), r.end()); });
  }
}  // namespace pscreep
