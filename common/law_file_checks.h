// What a calibrated law file (calibrated_law.json) must be before its numbers are used: the
// format and version this code writes, finite positive coefficients, and validity ranges that
// are ranges. One call wherever the file is read.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace pscreep
{
  /// Throws InputError("<what>: ...") naming the first thing that is wrong.
  void check_calibrated_law_file(const nlohmann::json &j, const std::string &what);
}  // namespace pscreep
