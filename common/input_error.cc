#include "input_error.h"

#include <cmath>
#include <sstream>

namespace pscreep
{
  std::string format_number(double x)
  {
    std::ostringstream s;
    s << x;
    return s.str();
  }

  void require_finite_field(const std::vector<double> &values, const std::string &what, const std::string &field,
                            double lower)
  {
    for (std::size_t k = 0; k < values.size(); ++k)
      if (!std::isfinite(values[k]) || values[k] < lower)
        throw InputError(what + " holds " + (std::isfinite(values[k]) ? "an out-of-range" : "a non-finite") +
                         " value in " + field + " (entry " + std::to_string(k) + ": " + format_number(values[k]) +
                         (std::isfinite(lower) ? ", must be >= " + format_number(lower) : std::string()) + ")");
  }

  void throw_out_of_range(const std::string &name, double value, const std::string &allowed)
  {
    std::ostringstream s;
    s << "parameter '" << name << "' = " << value << " is out of range: must be " << allowed;
    throw InputError(s.str());
  }
}  // namespace pscreep
