// Text as the inputs hold it: trimming, lists, whole files and numbers read strictly (all of the
// text must be the number, so "1e5abc" is refused). Every module reads text through these.
#pragma once

#include <string>
#include <vector>

namespace pscreep
{
  /// `s` without the blanks (spaces, tabs, carriage returns) at its ends.
  std::string trim(const std::string &s);
  /// The items of a `separator`-separated list, each trimmed; no items for an empty text. Empty
  /// items are kept, a trailing one too ("a," is "a" and ""): whether they are errors is the
  /// caller's rule.
  std::vector<std::string> split_list(const std::string &text, char separator = ',');

  /// Throws InputError naming `what` unless `path` is a regular file (after symbolic links) of
  /// at most `max_bytes`: a FIFO, a device or a directory is refused before it is opened, so
  /// that reading it can neither hang nor run on without end.
  void require_regular_file(const std::string &path, const std::string &what, unsigned long long max_bytes = ~0ull);
  /// The full contents of a regular text file of at most 16 MiB (throws InputError otherwise).
  std::string read_text_file(const std::string &path);

  /// A number as a user means it: true if the whole text (blanks around it aside) is one finite
  /// value of normal size (or 0), then in `value`.
  bool strict_double(const std::string &text, double &value);
  /// strict_double, or an InputError naming `what` ("parameter 'Pack/Mean radius'").
  double parse_double(const std::string &what, const std::string &text);
  /// x as the shortest text that reads back as x (20e-6 -> "2e-05", not 2.0000000000000002e-05).
  std::string exact_text(double x);
  /// The first three of `names`, quoted and comma-separated, with ", ..." if there are more:
  /// for messages that name what they refuse.
  std::string list_some(const std::vector<std::string> &names);
}  // namespace pscreep
