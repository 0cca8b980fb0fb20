#include "parameters.h"

#include "input_error.h"
#include "text.h"

#include <deal.II/base/exceptions.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace pscreep
{
  namespace
  {
    std::string doc_with_unit(const std::string &unit, const std::string &documentation)
    {
      return "[" + (unit.empty() ? std::string("-") : unit) + "] " + documentation;
    }

    // deal.II's exception texts span several indented lines; fold them into one.
    std::string one_line(const dealii::ExceptionBase &e)
    {
      std::ostringstream s;
      e.print_info(s);
      std::string out, word;
      std::istringstream in(s.str());
      while (in >> word) out += (out.empty() ? "" : " ") + word;
      return out;
    }

    // A default as the input file would say it: 1e-06 or 0.074 (short), exact to the last bit.
    std::string default_text(double value)
    {
      std::ostringstream shortv;
      shortv << value;
      if (std::stod(shortv.str()) == value) return shortv.str();
      std::ostringstream v;
      v.precision(17);
      v << value;
      return v.str();
    }

    void declare(dealii::ParameterHandler &prm, const std::string &name, const std::string &default_value,
                 const dealii::Patterns::PatternBase &pattern, const std::string &unit,
                 const std::string &documentation)
    {
      prm.declare_entry(name, default_value, pattern, doc_with_unit(unit, documentation));
    }
  }  // namespace

  // The actions below run after deal.II has matched the value against the pattern. They never
  // throw: the values a pattern lets through but a run cannot use are reported with the
  // entry's full name once reading ends, by read_parameters (subnormal numbers, bad items of
  // a List of Double) or by the section's validate() (NumberList::check of a free-text list).
  void add_parameter(dealii::ParameterHandler &prm, const std::string &name, double &member, const std::string &unit,
                     const std::string &documentation, const dealii::Patterns::PatternBase &pattern)
  {
    declare(prm, name, default_text(member), pattern, unit, documentation);
    prm.add_action(name, [&member](const std::string &value) { member = std::strtod(value.c_str(), nullptr); });
  }

  void add_parameter(dealii::ParameterHandler &prm, const std::string &name, long &member, const std::string &unit,
                     const std::string &documentation, const dealii::Patterns::PatternBase &pattern)
  {
    add_integer_parameter(
      prm, name, member, [&member](long v) { member = v; }, unit, documentation, pattern);
  }

  void add_integer_parameter(dealii::ParameterHandler &prm, const std::string &name, long default_value,
                             std::function<void(long)> assign, const std::string &unit,
                             const std::string &documentation, const dealii::Patterns::PatternBase &pattern)
  {
    declare(prm, name, std::to_string(default_value), pattern, unit, documentation);
    prm.add_action(name, [assign](const std::string &value) { assign(std::strtol(value.c_str(), nullptr, 10)); });
  }

  void add_parameter(dealii::ParameterHandler &prm, const std::string &name, bool &member, const std::string &unit,
                     const std::string &documentation)
  {
    declare(prm, name, member ? "true" : "false", dealii::Patterns::Bool(), unit, documentation);
    prm.add_action(name, [&member](const std::string &value) { member = value == "true" || value == "yes"; });
  }

  void add_parameter(dealii::ParameterHandler &prm, const std::string &name, std::string &member,
                     const std::string &unit, const std::string &documentation,
                     const dealii::Patterns::PatternBase &pattern)
  {
    declare(prm, name, member, pattern, unit, documentation);
    prm.add_action(name, [&member](const std::string &value) { member = value; });
  }

  namespace
  {
    // The numbers of a list as far as they read (the errors are check()'s).
    std::vector<double> lenient_list(const std::string &text)
    {
      try
        {
          return parse_double_list("", text);
        }
      catch (const InputError &)
        {
          return {};
        }
    }
  }  // namespace

  NumberList::NumberList(const char *text_) : text(text_), values(lenient_list(text)) {}

  NumberList::NumberList(const std::vector<double> &v) { *this = v; }

  NumberList &NumberList::operator=(const std::vector<double> &v)
  {
    text.clear();
    for (const double x : v) text += (text.empty() ? "" : ", ") + default_text(x);
    values = v;
    return *this;
  }

  void NumberList::check(const std::string &name) const { parse_double_list(name, text); }

  void add_parameter(dealii::ParameterHandler &prm, const std::string &name, NumberList &member,
                     const std::string &unit, const std::string &documentation,
                     const dealii::Patterns::PatternBase &pattern)
  {
    declare(prm, name, member.text, pattern, unit, documentation);
    prm.add_action(name, [&member](const std::string &value) {
      member.text = value;
      member.values = lenient_list(value);
    });
  }

  void add_selection_parameter(dealii::ParameterHandler &prm, const std::string &name,
                               const std::vector<std::string> &names, std::size_t default_index,
                               std::function<void(std::size_t)> assign, const std::string &unit,
                               const std::string &documentation)
  {
    std::string choices;
    for (const std::string &n : names) choices += (choices.empty() ? "" : "|") + n;
    declare(prm, name, names.at(default_index), dealii::Patterns::Selection(choices), unit, documentation);
    prm.add_action(name, [names, assign](const std::string &value) {
      for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == value) assign(i);
    });
  }

  namespace
  {
    // One parameter file as deal.II should see it: the UTF-8 byte-order mark dropped, CRLF
    // line ends made LF, no control bytes, and every `include` expanded in place (so that a
    // file that includes itself, directly or through others, is an error and not a crash).
    struct PrmSource
    {
      std::string text;
      // For each line of `text`, the file and line it came from.
      std::vector<std::pair<std::string, unsigned int>> origin;
    };

    // Text a parameter file may hold: UTF-8 without control bytes (tabs allowed).
    bool is_text(const std::string &s)
    {
      for (std::size_t i = 0; i < s.size();)
        {
          const unsigned char c = s[i];
          if ((c < 0x20 && c != '\t') || c == 0x7f) return false;
          const std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
          if (n == 0 || i + n > s.size()) return false;
          for (std::size_t k = 1; k < n; ++k)
            if ((static_cast<unsigned char>(s[i + k]) >> 6) != 0x2) return false;
          i += n;
        }
      return true;
    }

    constexpr unsigned int max_include_depth = 16;
    constexpr std::size_t max_input_bytes = 16u << 20;

    void append_file(PrmSource &out, const std::string &file, std::vector<std::string> &stack)
    {
      namespace fs = std::filesystem;
      std::error_code ec;
      const std::string key = fs::weakly_canonical(fs::path(file), ec).string();
      for (const std::string &f : stack)
        if (f == key) throw InputError("input file '" + file + "' includes itself (through " + stack.back() + ")");
      if (stack.size() >= max_include_depth)
        throw InputError("input file '" + file + "': includes nested deeper than " + std::to_string(max_include_depth));
      require_regular_file(file, "input file", max_input_bytes);
      std::ifstream in(file, std::ios::binary);
      if (!in) throw InputError("cannot open input file '" + file + "'");
      std::ostringstream raw;
      raw << in.rdbuf();
      std::string text = raw.str();
      if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);
      stack.push_back(key);
      std::istringstream lines(text);
      unsigned int number = 0;
      for (std::string line; std::getline(lines, line);)
        {
          ++number;
          if (!line.empty() && line.back() == '\r') line.pop_back();
          if (!is_text(line))
            throw InputError("input file '" + file + "' line " + std::to_string(number) +
                             ": control or binary bytes (not a UTF-8 text parameter file)");
          const std::string t = trim(line);
          if (t.size() > 8 && (t.compare(0, 8, "include ") == 0 || t.compare(0, 8, "INCLUDE ") == 0 ||
                               t.compare(0, 8, "include\t") == 0))
            {
              const std::string target = trim(t.substr(8));
              if (target.empty())
                throw InputError("input file '" + file + "' line " + std::to_string(number) +
                                 ": include needs a file name");
              append_file(out, target, stack);
              continue;
            }
          out.text += line + "\n";
          out.origin.emplace_back(file, number);
        }
      stack.pop_back();
    }

    // deal.II reports "Line <n> of file <name>" of the expanded text: name the real place.
    std::string locate(const std::string &message, const PrmSource &source)
    {
      static const std::regex line_ref("Line <([0-9]+)> of file <[^>]*>");
      std::smatch m;
      if (!std::regex_search(message, m, line_ref)) return message;
      const unsigned long n = std::stoul(m[1].str());
      if (n == 0 || n > source.origin.size()) return message;
      const auto &[file, line] = source.origin[n - 1];
      return m.prefix().str() + "line " + std::to_string(line) + " of file '" + file + "'" + m.suffix().str();
    }

    std::string printable(const std::string &value) { return value.size() > 60 ? value.substr(0, 60) + "..." : value; }

    void check_double(const std::string &name, const std::string &item)
    {
      double v;
      if (!strict_double(item, v))
        throw InputError("parameter '" + name + "' = '" + printable(item) +
                         "' is not a finite number of normal size (|v| between 2.2e-308 and 1.8e308, or 0)");
    }

    // Every Double and list-of-Double entry of the tree is checked after reading: deal.II's
    // patterns accept underflowing and subnormal values that a bound member would take silently.
    void check_values(const nlohmann::json &node, const std::string &path)
    {
      for (auto it = node.begin(); it != node.end(); ++it)
        {
          const nlohmann::json &v = it.value();
          if (!v.is_object()) continue;
          const std::string name = path.empty() ? it.key() : path + "/" + it.key();
          if (!v.contains("value"))
            {
              check_values(v, name);
              continue;
            }
          const std::string value = v["value"].get<std::string>();
          if (!is_text(value)) throw InputError("parameter '" + name + "': the value contains control or binary bytes");
          const std::string pattern = v.value("pattern_description", std::string());
          if (pattern.compare(0, 7, "[Double") == 0) check_double(name, value);
          else if (pattern.compare(0, 17, "[List of <[Double") == 0) parse_double_list(name, value);
        }
    }

    void check_parameter_values(const dealii::ParameterHandler &prm)
    {
      std::ostringstream json;
      prm.print_parameters(json, dealii::ParameterHandler::OutputStyle::JSON);
      nlohmann::json tree;
      try
        {
          tree = nlohmann::json::parse(json.str());
        }
      catch (const nlohmann::json::exception &)
        {
          throw InputError("the parameter values are not UTF-8 text");
        }
      check_values(tree, "");
    }
  }  // namespace

  void read_parameters(dealii::ParameterHandler &prm, const std::string &input_file,
                       const std::vector<std::string> &overrides)
  {
    if (!input_file.empty())
      {
        PrmSource source;
        std::vector<std::string> stack;
        append_file(source, input_file, stack);
        bool sets_something = false;
        for (std::istringstream lines(source.text); !sets_something;)
          {
            std::string line;
            if (!std::getline(lines, line)) break;
            const std::string t = trim(line.substr(0, line.find('#')));
            sets_something = !t.empty();
          }
        if (!sets_something)
          throw InputError("input file '" + input_file + "' sets no parameter (empty?): give at least one 'set' line");
        try
          {
            std::istringstream in(source.text);
            prm.parse_input(in, input_file, "", false);
          }
        catch (const dealii::ExceptionBase &e)
          {
            throw InputError("in input file '" + input_file + "': " + locate(one_line(e), source));
          }
      }
    for (const std::string &o : overrides)
      {
        if (!is_text(o)) throw InputError("--set: the value contains control or binary bytes (not UTF-8 text)");
        const auto eq = o.find('=');
        if (eq == std::string::npos) throw InputError("--set '" + o + "': expected \"Section/Name=value\"");
        const std::string path = trim(o.substr(0, eq)), value = trim(o.substr(eq + 1));
        std::vector<std::string> parts;
        std::istringstream in(path);
        for (std::string p; std::getline(in, p, '/');) parts.push_back(trim(p));
        if (parts.empty() || parts.back().empty()) throw InputError("--set '" + o + "': missing parameter name");
        unsigned int entered = 0;
        try
          {
            for (unsigned int i = 0; i + 1 < parts.size(); ++i, ++entered) prm.enter_subsection(parts[i]);
            // get() throws for an undeclared entry: a misspelt override is an error.
            prm.get(parts.back());
            prm.set(parts.back(), value);
          }
        catch (const dealii::ExceptionBase &e)
          {
            for (; entered > 0; --entered) prm.leave_subsection();
            throw InputError("--set '" + o + "': unknown parameter or invalid value (" + one_line(e) + ")");
          }
        for (; entered > 0; --entered) prm.leave_subsection();
      }
    check_parameter_values(prm);
  }

  namespace
  {
    std::vector<std::string> split_path(const std::string &path)
    {
      std::vector<std::string> parts;
      std::istringstream in(path);
      for (std::string p; std::getline(in, p, '/');) parts.push_back(p);
      return parts;
    }
  }  // namespace

  std::string get_entry(dealii::ParameterHandler &prm, const std::string &path)
  {
    const auto parts = split_path(path);
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) prm.enter_subsection(parts[i]);
    const std::string v = prm.get(parts.back());
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) prm.leave_subsection();
    return v;
  }

  std::string override_path(const std::string &override_text)
  {
    std::string path;
    for (const std::string &part : split_list(override_text.substr(0, override_text.find('=')), '/'))
      path += (path.empty() ? "" : "/") + part;  // split_list trims each part
    return path;
  }

  void set_entry(dealii::ParameterHandler &prm, const std::string &path, const std::string &value)
  {
    const auto parts = split_path(path);
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) prm.enter_subsection(parts[i]);
    prm.set(parts.back(), value);
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) prm.leave_subsection();
  }

  std::string exact_list_text(const std::vector<double> &values)
  {
    std::string text;
    for (double x : values) text += (text.empty() ? "" : ", ") + exact_text(x);
    return text;
  }

  std::vector<double> parse_double_list(const std::string &name, const std::string &text)
  {
    std::vector<double> values;
    if (trim(text).empty()) return values;
    for (const std::string &item : split_list(text))
      {
        if (item.empty())
          throw InputError("parameter '" + name + "': empty item in the list '" + printable(text) + "'");
        double v = 0.;
        if (!strict_double(item, v)) check_double(name, item);
        values.push_back(v);
      }
    return values;
  }
}  // namespace pscreep
