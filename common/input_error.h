// One kind of error for everything a user can get wrong in an input: it names the
// parameter, its value and what is allowed, so the message fits on one line.
#pragma once

#include <sstream>
#include <stdexcept>
#include <limits>
#include <string>
#include <vector>

namespace pscreep
{
  class InputError : public std::runtime_error
  {
  public:
    explicit InputError(const std::string &message) : std::runtime_error(message) {}
  };

  /// A solver that did not converge: the message says what to change.
  class ConvergenceError : public std::runtime_error
  {
  public:
    explicit ConvergenceError(const std::string &message) : std::runtime_error(message) {}
  };

  /// x as `operator<<` writes it (6 significant digits): for messages and JSON keys.
  std::string format_number(double x);

  /// Throws InputError("parameter 'name' = value is out of range: must be <allowed>").
  [[noreturn]] void throw_out_of_range(const std::string &name, double value, const std::string &allowed);

  inline void require_positive(const std::string &name, double value, const std::string &unit)
  {
    if (!(value > 0.)) throw_out_of_range(name, value, "> 0" + (unit.empty() ? std::string() : " " + unit));
  }
  inline void require_range(const std::string &name, double value, double lo, double hi, const std::string &allowed)
  {
    if (!(value >= lo && value <= hi)) throw_out_of_range(name, value, allowed);
  }

  /// A field read back from a file (`what`: the file, `field`: the dataset): throws InputError
  /// naming both at the first value that is not finite or is below `lower`.
  void require_finite_field(const std::vector<double> &values, const std::string &what, const std::string &field,
                            double lower = -std::numeric_limits<double>::infinity());
}  // namespace pscreep
