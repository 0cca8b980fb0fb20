// One BLAS thread per process. CHOLMOD's supernodes and deal.II's direct solvers call the system
// BLAS; Debian's OpenBLAS runs its own pthreads, which ignore OpenMP and TBB. One thread keeps
// results independent of the machine's core count (bitwise), as the thread-count promise of
// the aggregate model needs.
#pragma once

#include <string>

namespace pscreep
{
  /// Holds OpenBLAS at one thread and stops the worker threads it started when it loaded (one
  /// per further core, which spin for about 0.1 s of CPU before they sleep). Looked up at run
  /// time, so that any other BLAS works unchanged; calling it again is harmless.
  void hold_blas_at_one_thread();
  /// OpenBLAS's own configuration string ("OpenBLAS 0.3.21 ... SkylakeX ..."); empty for another BLAS.
  std::string blas_configuration();
}  // namespace pscreep
