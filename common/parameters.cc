#include "parameters.h"

#include "input_error.h"

#include <deal.II/base/exceptions.h>

#include <fstream>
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

    std::string trim(const std::string &s)
    {
      const auto b = s.find_first_not_of(" \t");
      if (b == std::string::npos) return "";
      const auto e = s.find_last_not_of(" \t");
      return s.substr(b, e - b + 1);
    }
  }  // namespace

  void declare_entry(dealii::ParameterHandler &prm, const std::string &name, double default_value,
                     const dealii::Patterns::PatternBase &pattern, const std::string &unit,
                     const std::string &documentation)
  {
    std::ostringstream v;
    v.precision(17);
    v << default_value;
    // Print defaults like 1e-06 or 40e-6 compactly but exactly.
    std::ostringstream shortv;
    shortv << default_value;
    const std::string text = std::stod(shortv.str()) == default_value ? shortv.str() : v.str();
    prm.declare_entry(name, text, pattern, doc_with_unit(unit, documentation));
  }

  void declare_entry(dealii::ParameterHandler &prm, const std::string &name,
                     const std::string &default_value, const dealii::Patterns::PatternBase &pattern,
                     const std::string &unit, const std::string &documentation)
  {
    prm.declare_entry(name, default_value, pattern, doc_with_unit(unit, documentation));
  }

  std::string read_text_file(const std::string &path)
  {
    std::ifstream in(path);
    if (!in) throw InputError("cannot open file '" + path + "' for reading");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  void read_parameters(dealii::ParameterHandler &prm, const std::string &input_file,
                       const std::vector<std::string> &overrides)
  {
    if (!input_file.empty())
      {
        std::ifstream test(input_file);
        if (!test) throw InputError("cannot open input file '" + input_file + "'");
        try
          {
            prm.parse_input(input_file, "", false, false);
          }
        catch (const dealii::ExceptionBase &e)
          {
            throw InputError("in input file '" + input_file + "': " + one_line(e));
          }
      }
    for (const std::string &o : overrides)
      {
        const auto eq = o.find('=');
        if (eq == std::string::npos)
          throw InputError("--set '" + o + "': expected \"Section/Name=value\"");
        const std::string path = trim(o.substr(0, eq)), value = trim(o.substr(eq + 1));
        std::vector<std::string> parts;
        std::istringstream in(path);
        for (std::string p; std::getline(in, p, '/');) parts.push_back(trim(p));
        if (parts.empty() || parts.back().empty())
          throw InputError("--set '" + o + "': missing parameter name");
        unsigned int entered = 0;
        try
          {
            for (unsigned int i = 0; i + 1 < parts.size(); ++i, ++entered)
              prm.enter_subsection(parts[i]);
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
  }

  std::vector<double> parse_double_list(const std::string &name, const std::string &text)
  {
    std::vector<double> values;
    std::istringstream in(text);
    for (std::string item; std::getline(in, item, ',');)
      {
        item = trim(item);
        if (item.empty()) continue;
        std::size_t used = 0;
        double v;
        try
          {
            v = std::stod(item, &used);
          }
        catch (...)
          {
            used = 0;
          }
        if (used != item.size())
          throw InputError("parameter '" + name + "': '" + item + "' is not a number");
        values.push_back(v);
      }
    return values;
  }
}  // namespace pscreep
