// Threads of the aggregate model: a parallel loop over independent items (contacts, spheres)
// on TBB's pool. Every item writes only its own output, and every sum over items is taken
// afterwards in item order, so results are bitwise identical for any number of threads.
#pragma once

#include <algorithm>
#include <cstddef>
#include <functional>
#include <vector>

namespace pscreep::aggregate_dem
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
  void parallel_for(std::size_t n, std::size_t grain, const std::function<void(std::size_t begin, std::size_t end)> &f);

  /// The fixed chunks of [0, n): chunk c is [c grain, min(n, (c + 1) grain)), whatever the threads.
  inline std::size_t chunk_count(std::size_t n, std::size_t grain) { return (n + grain - 1) / grain; }

  /// Calls f(c, begin, end) on every fixed chunk c of [0, n), possibly in parallel (inline, in
  /// chunk order, for one chunk or one thread). What each chunk writes to slot c, taken in chunk
  /// order afterwards, does not depend on the number of threads.
  void parallel_chunks(std::size_t n, std::size_t grain,
                       const std::function<void(std::size_t c, std::size_t begin, std::size_t end)> &f);

  /// max(0, term(0), ..., term(n - 1)), the terms formed in parallel. A maximum does not depend
  /// on the order it is taken in, so this is bitwise the serial loop's.
  template <typename Term>
  double parallel_max(std::size_t n, std::size_t grain, const Term &term)
  {
    std::vector<double> chunk_max(chunk_count(n, grain), 0.);
    parallel_chunks(n, grain, [&](std::size_t c, std::size_t begin, std::size_t end) {
      double m = 0.;
      for (std::size_t i = begin; i < end; ++i) m = std::max(m, term(i));
      chunk_max[c] = m;
    });
    double m = 0.;
    for (double c : chunk_max) m = std::max(m, c);
    return m;
  }

  /// Adds `terms` to `sum` in item order on one thread: with terms formed in parallel, bitwise
  /// the serial loop `for i: sum += term(i)` (the additions are what cannot be split).
  inline double ordered_sum(double sum, const std::vector<double> &terms)
  {
    for (double t : terms) sum += t;
    return sum;
  }
}  // namespace pscreep::aggregate_dem
