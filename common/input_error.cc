#include "input_error.h"

namespace pscreep
{
  std::string format_number(double x)
  {
    std::ostringstream s;
    s << x;
    return s.str();
  }

  void throw_out_of_range(const std::string &name, double value, const std::string &allowed)
  {
    std::ostringstream s;
    s << "parameter '" << name << "' = " << value << " is out of range: must be " << allowed;
    throw InputError(s.str());
  }
}  // namespace pscreep
