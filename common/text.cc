#include "text.h"

#include "input_error.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace pscreep
{
  std::string trim(const std::string &s)
  {
    const char *blanks = " \t\r";
    const auto b = s.find_first_not_of(blanks);
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(blanks) - b + 1);
  }

  std::vector<std::string> split_list(const std::string &text, char separator)
  {
    std::vector<std::string> items;
    if (text.empty()) return items;
    for (std::size_t begin = 0;;)
      {
        const std::size_t end = text.find(separator, begin);
        items.push_back(trim(text.substr(begin, end == std::string::npos ? std::string::npos : end - begin)));
        if (end == std::string::npos) return items;
        begin = end + 1;
      }
  }

  void require_regular_file(const std::string &path, const std::string &what, unsigned long long max_bytes)
  {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (ec || !fs::exists(status)) throw InputError(what + " '" + path + "' does not exist");
    if (fs::is_directory(status)) throw InputError("cannot read " + what + " '" + path + "': it is a directory");
    if (!fs::is_regular_file(status))
      throw InputError("cannot read " + what + " '" + path + "': not a regular file (a FIFO, socket or device)");
    const auto size = fs::file_size(path, ec);
    if (!ec && size > max_bytes)
      throw InputError(what + " '" + path + "' has " + std::to_string(size) + " bytes, more than the " +
                       std::to_string(max_bytes) + " such a file can have");
  }

  std::string read_text_file(const std::string &path)
  {
    require_regular_file(path, "file", 16ull << 20);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError("cannot open file '" + path + "' for reading");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  bool strict_double(const std::string &text, double &value)
  {
    const std::string t = trim(text);
    if (t.empty()) return false;
    errno = 0;
    char *end = nullptr;
    value = std::strtod(t.c_str(), &end);
    if (end != t.c_str() + t.size() || errno == ERANGE) return false;
    return std::isfinite(value) && (value == 0. || std::abs(value) >= std::numeric_limits<double>::min());
  }

  double parse_double(const std::string &what, const std::string &text)
  {
    double value = 0.;
    if (!strict_double(text, value)) throw InputError(what + ": '" + text + "' is not a finite number");
    return value;
  }

  std::string exact_text(double x)
  {
    for (int digits = 15;; ++digits)
      {
        std::ostringstream s;
        s << std::setprecision(digits) << x;
        if (std::stod(s.str()) == x || digits == 17) return s.str();
      }
  }

  std::string list_some(const std::vector<std::string> &names)
  {
    std::string out;
    for (std::size_t i = 0; i < names.size() && i < 3; ++i) out += (i ? ", '" : "'") + names[i] + "'";
    return names.size() > 3 ? out + ", ..." : out;
  }
}  // namespace pscreep
