// Threads of the aggregate model: a parallel loop over independent items (contacts, spheres)
// on TBB's pool. Every item writes only its own output, and every sum over items is taken
// afterwards in item order, so results are bitwise identical for any number of threads.
#pragma once

#include <cstddef>
#include <functional>

namespace pscreep
{
  /// Limits the threads of every later parallel_for (0: all cores, one per rank under mpirun
  /// with several ranks). Process-wide.
  void set_thread_count(unsigned int n);
  /// The limit in force (all cores unless set).
  unsigned int thread_count();

  /// Items per parallel chunk: below twice this a loop runs inline (threads do not pay off).
  /// The chunking never changes a result: every item writes only its own output.
  constexpr std::size_t sphere_grain = 256, contact_grain = 256;

  /// Calls f(begin, end) on chunks of [0, n) of at least `grain` items, possibly in parallel.
  /// Short loops (n < 2 grain or one thread) run inline: threads only pay off on large packs.
  void parallel_for(std::size_t n, std::size_t grain,
                    const std::function<void(std::size_t begin, std::size_t end)> &f);
}  // namespace pscreep
