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
  /// Whether the address space left under the process's limit (ulimit -v) can hold an OpenBLAS
  /// buffer: OpenBLAS allocates 128 MB per thread and, when that fails, retries without end (a
  /// hang at start-up or in the first solve). Probes by allocating (not touching) 256 MB.
  bool blas_buffer_fits();
  /// OpenBLAS's own configuration string ("OpenBLAS 0.3.21 ... SkylakeX ..."); empty for another BLAS.
  std::string blas_configuration();
}  // namespace pscreep
