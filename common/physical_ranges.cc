#include "physical_ranges.h"

#include "input_error.h"

#include <unistd.h>

#include <cstdio>

namespace pscreep
{
  void require_temperature(const std::string &name, double T)
  {
    require_range(name, T, 273., 1986., "in [273, 1986] K (liquid pore water to the melting point of quartz)");
  }

  void require_pressure(const std::string &name, double p)
  {
    if (!(p > 0. && p <= 2e9)) throw_out_of_range(name, p, "in (0, 2e9] Pa (grains crush far below 2 GPa)");
  }

  void require_grain_radius(const std::string &name, double r)
  {
    require_range(name, r, 1e-7, 1e-2, "in [1e-7, 1e-2] m (0.1 um to 1 cm: a grain)");
  }

  void require_retardation(const std::string &name, double fr)
  {
    if (!(fr >= 1e-12 && fr <= 1.)) throw_out_of_range(name, fr, "in [1e-12, 1] (D = f_r D_m, a retardation)");
  }

  void require_count(const std::string &name, long long n, long long max)
  {
    if (n < 1 || n > max) throw_out_of_range(name, double(n), "in [1, " + std::to_string(max) + "]");
  }

  double physical_memory()
  {
    const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGESIZE);
    return pages > 0 && size > 0 ? double(pages) * double(size) : 8e9;
  }

  void require_memory(const std::string &name, double value, double bytes)
  {
    const double available = physical_memory();
    if (bytes <= available) return;
    char text[200];
    std::snprintf(text, sizeof text,
                  "parameter '%s' = %.6g needs about %.3g GB of memory, more than the %.3g GB of this machine",
                  name.c_str(), value, bytes / 1e9, available / 1e9);
    throw InputError(text);
  }
}  // namespace pscreep
