// Helpers around deal.II's ParameterHandler: declaring an entry with its unit, and reading
// an input file plus command-line overrides with errors that fit on one line.
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace pscreep
{
  /// Declares `name` with a default, a pattern, and documentation that starts with the unit,
  /// "[m] ...", so that `pscreep <command> --help` shows default, range and unit together.
  void declare_entry(dealii::ParameterHandler &prm, const std::string &name, double default_value,
                     const dealii::Patterns::PatternBase &pattern, const std::string &unit,
                     const std::string &documentation);
  void declare_entry(dealii::ParameterHandler &prm, const std::string &name,
                     const std::string &default_value, const dealii::Patterns::PatternBase &pattern,
                     const std::string &unit, const std::string &documentation);

  /// Reads the file (unknown or misspelt entries are errors) and then applies each
  /// "Section/Subsection/Name=value" override in order. Throws InputError with one line.
  void read_parameters(dealii::ParameterHandler &prm, const std::string &input_file,
                       const std::vector<std::string> &overrides);

  /// A comma-separated list of doubles, e.g. "0.01, 0.05"; throws InputError naming `name`.
  std::vector<double> parse_double_list(const std::string &name, const std::string &text);

  /// The full contents of a file (throws InputError if it cannot be read).
  std::string read_text_file(const std::string &path);
}  // namespace pscreep
