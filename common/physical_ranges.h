// Physical bounds shared by every command, checked before a run starts: values inside the
// declared patterns but outside the range where the model means anything (a temperature of
// 1e300 K) are input errors, not long runs that end in NaN.
#pragma once

#include <string>

namespace pscreep
{
  /// Pore fluid present (T >= 273 K) and quartz solid (T < 1986 K, its melting point).
  void require_temperature(const std::string &name, double T);
  /// An effective pressure of at most 2 GPa: quartz grains crush at a few hundred MPa, and
  /// the small-strain contact theory fails long before.
  void require_pressure(const std::string &name, double p);
  /// A grain radius of 0.1 um to 1 cm: sand and silt grains, the scale of the contact model.
  void require_grain_radius(const std::string &name, double r);
  /// D = f_r D_m in the film: a retardation, 0 < f_r <= 1.
  void require_retardation(const std::string &name, double fr);
  /// A count that sets the work of a loop: 1 <= n <= max (a bound on the run time).
  void require_count(const std::string &name, long long n, long long max);

  /// Physical memory of this machine in bytes.
  double physical_memory();
  /// Refuses a run whose estimated memory exceeds the physical memory, naming the figure.
  void require_memory(const std::string &name, double value, double bytes);
}  // namespace pscreep
