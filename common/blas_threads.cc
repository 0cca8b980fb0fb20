#include "blas_threads.h"

#include <dlfcn.h>

#include <cstdlib>

namespace pscreep
{
  void hold_blas_at_one_thread()
  {
    using SetThreads = void (*)(int);
    using Shutdown = void (*)();
    const auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
    if (!set) return;  // not OpenBLAS
    set(1);
    // OpenBLAS's own pool shutdown (it runs it before a fork). With one thread set its calls run
    // in the caller; a later request for more threads starts the pool again.
    if (const auto shutdown = reinterpret_cast<Shutdown>(dlsym(RTLD_DEFAULT, "blas_thread_shutdown_"))) shutdown();
  }

  bool blas_buffer_fits()
  {
    void *probe = std::malloc(std::size_t(256) << 20);  // mapped, never touched: costs no memory
    std::free(probe);
    return probe != nullptr;
  }

  std::string blas_configuration()
  {
    using GetConfig = const char *(*)();
    const auto config = reinterpret_cast<GetConfig>(dlsym(RTLD_DEFAULT, "openblas_get_config"));
    return config ? config() : "";
  }
}  // namespace pscreep
