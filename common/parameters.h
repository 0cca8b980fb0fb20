// Helpers around deal.II's ParameterHandler: binding a struct member to an entry with its
// unit, and reading an input file plus command-line overrides with errors that fit on one line.
//
// The idiom of every parameter section (as deal.II's ParameterHandler::add_parameter):
//   struct PackParameters {
//     double mean_radius = 20e-6;   // the default, written once
//     void add_parameters(dealii::ParameterHandler &prm);   // binds each member to its entry
//     void validate() const;        // the checks that involve several members
//   };
//   add_parameter(prm, "Mean radius", mean_radius, "m", "Mean sphere radius.", Double(0.));
// The struct must outlive every parse or `set` of `prm`: reading the file and each --set
// writes the new value straight into the member.
#pragma once

#include "text.h"  // exact_text, strict_double: the numbers of the entries

#include <deal.II/base/parameter_handler.h>

#include <functional>
#include <initializer_list>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace pscreep
{
  /// Declares `name` in the current subsection with the member's current value as default,
  /// and binds the member: every parse or `set` of the entry writes the new value into it.
  /// The documentation starts with the unit, "[m] ...", so that `pscreep <command> --help`
  /// shows default, range and unit together. Values are checked by the pattern (and by
  /// read_parameters for numbers of normal size); checks across members belong to validate().
  void add_parameter(dealii::ParameterHandler &prm, const std::string &name, double &member, const std::string &unit,
                     const std::string &documentation, const dealii::Patterns::PatternBase &pattern);
  void add_parameter(dealii::ParameterHandler &prm, const std::string &name, long &member, const std::string &unit,
                     const std::string &documentation, const dealii::Patterns::PatternBase &pattern);
  void add_parameter(dealii::ParameterHandler &prm, const std::string &name, bool &member, const std::string &unit,
                     const std::string &documentation);
  void add_parameter(dealii::ParameterHandler &prm, const std::string &name, std::string &member,
                     const std::string &unit, const std::string &documentation,
                     const dealii::Patterns::PatternBase &pattern);
  /// A list of numbers bound to one entry: its text as an input file has it (so a default
  /// is written once, as text: "0, 40e6, 80e6") and the numbers the text holds.
  struct NumberList
  {
    NumberList(const char *text = "");
    NumberList(const std::vector<double> &numbers);
    NumberList &operator=(const std::vector<double> &numbers);
    NumberList &operator=(std::initializer_list<double> numbers) { return *this = std::vector<double>(numbers); }
    /// Throws InputError naming `name` (the full "Section/Name") for an empty item or a
    /// number that is not finite and of normal size; validate() functions call it.
    void check(const std::string &name) const;

    std::vector<double>::const_iterator begin() const { return values.begin(); }
    std::vector<double>::const_iterator end() const { return values.end(); }
    std::size_t size() const { return values.size(); }
    bool empty() const { return values.empty(); }
    double operator[](std::size_t i) const { return values[i]; }
    operator const std::vector<double> &() const { return values; }

    std::string text;
    std::vector<double> values;
  };
  void add_parameter(dealii::ParameterHandler &prm, const std::string &name, NumberList &member,
                     const std::string &unit, const std::string &documentation,
                     const dealii::Patterns::PatternBase &pattern);

  /// The steps behind the integer and enumeration templates below.
  void add_integer_parameter(dealii::ParameterHandler &prm, const std::string &name, long default_value,
                             std::function<void(long)> assign, const std::string &unit,
                             const std::string &documentation, const dealii::Patterns::PatternBase &pattern);
  void add_selection_parameter(dealii::ParameterHandler &prm, const std::string &name,
                               const std::vector<std::string> &names, std::size_t default_index,
                               std::function<void(std::size_t)> assign, const std::string &unit,
                               const std::string &documentation);

  /// Any other integer type (unsigned int, std::size_t, ...), through a long.
  template <typename Int, typename = std::enable_if_t<std::is_integral_v<Int> && !std::is_same_v<Int, bool> &&
                                                      !std::is_same_v<Int, long>>>
  void add_parameter(dealii::ParameterHandler &prm, const std::string &name, Int &member, const std::string &unit,
                     const std::string &documentation, const dealii::Patterns::PatternBase &pattern)
  {
    add_integer_parameter(
      prm, name, static_cast<long>(member), [&member](long v) { member = static_cast<Int>(v); }, unit, documentation,
      pattern);
  }

  /// An enumeration chosen by name (Patterns::Selection of the names, in the order given).
  template <typename Enum, typename = std::enable_if_t<std::is_enum_v<Enum>>>
  void add_parameter(dealii::ParameterHandler &prm, const std::string &name, Enum &member,
                     const std::vector<std::pair<std::string, Enum>> &names, const std::string &unit,
                     const std::string &documentation)
  {
    std::vector<std::string> texts;
    std::size_t current = 0;
    for (std::size_t i = 0; i < names.size(); ++i)
      {
        texts.push_back(names[i].first);
        if (names[i].second == member) current = i;
      }
    add_selection_parameter(
      prm, name, texts, current, [&member, names](std::size_t i) { member = names[i].second; }, unit, documentation);
  }

  /// Reads the file (unknown or misspelt entries are errors) and then applies each
  /// "Section/Subsection/Name=value" override in order. Throws InputError with one line.
  void read_parameters(dealii::ParameterHandler &prm, const std::string &input_file,
                       const std::vector<std::string> &overrides);

  /// The value of the entry at `path` ("Section/Subsection/Name"), for code that sets up the
  /// parameters of another command (a study's runs, the calibration's aggregate check).
  std::string get_entry(dealii::ParameterHandler &prm, const std::string &path);
  /// "Section/Name" of a --set override "Section / Name = value", its parts trimmed.
  std::string override_path(const std::string &override_text);
  /// Sets the entry at `path` (its pattern checks the value; deal.II throws if it does not fit).
  void set_entry(dealii::ParameterHandler &prm, const std::string &path, const std::string &value);
  /// A list as the text of a list entry, each number by exact_text: "0, 4e+07, 8e+07".
  std::string exact_list_text(const std::vector<double> &values);

  /// A comma-separated list of doubles, e.g. "0.01, 0.05"; throws InputError naming `name`.
  std::vector<double> parse_double_list(const std::string &name, const std::string &text);
}  // namespace pscreep
