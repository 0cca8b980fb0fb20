// A plugin (common/plugin_registry.h) as a JSON object and back: {"model": <registered name>,
// <key>: <value>, ...}, one key per parameter of the plugin, named after its input entry in
// lower case with '_' for ' ' ("Flat fraction" -> "flat_fraction"). A law file records the
// flat geometry (or the rate law) it was fitted with this way, so a new plugin needs nothing
// beyond its own parameters() list and its registration.
#pragma once

#include "input_error.h"
#include "parameters.h"
#include "plugin_registry.h"

#include <deal.II/base/parameter_handler.h>

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace pscreep
{
  /// A plugin's parameters: (input entry name, value), as the plugin reports them.
  using PluginParameterValues = std::vector<std::pair<std::string, double>>;

  /// "Flat fraction" -> "flat_fraction".
  std::string plugin_json_key(const std::string &entry);
  /// The entry of section `section` of `prm` whose JSON key is `key`; empty if none.
  std::string plugin_entry_of_key(dealii::ParameterHandler &prm, const std::string &section, const std::string &key);

  /// {"model": name, key: value, ...}.
  nlohmann::json plugin_json(const std::string &name, const PluginParameterValues &parameters);

  /// Whether a key of a plugin's JSON object is information about a fit, not a parameter:
  /// "model", "fitted" and "<parameter>_error".
  bool is_plugin_metadata_key(const std::string &key);

  /// The plugin that `entry` names ("model", which must be registered), built from its
  /// parameters: each key that is not metadata must be a parameter of that plugin, set as if
  /// in section `section` of an input file (its pattern checks it). Errors: InputError naming
  /// `what`.
  template <class Base>
  std::unique_ptr<Base> plugin_from_json(const nlohmann::json &entry, const std::string &section,
                                         const std::string &what)
  {
    const auto &entries = PluginRegistry<Base>::instance().entries();
    if (!entry.is_object() || !entry.contains("model") || !entry["model"].is_string())
      throw InputError(what + ": no \"model\" name in " + entry.dump());
    const std::string model = entry["model"].get<std::string>();
    const auto it = entries.find(model);
    if (it == entries.end())
      {
        std::string names;
        for (const auto &e : entries) names += (names.empty() ? "" : ", ") + e.first;
        throw InputError(what + ": model '" + model + "' is not registered (" + names + ")");
      }
    std::unique_ptr<LawParameters> parameters = it->second.make_parameters();
    dealii::ParameterHandler prm;
    prm.enter_subsection(section);
    parameters->add_parameters(prm);
    prm.leave_subsection();
    for (auto item = entry.begin(); item != entry.end(); ++item)
      {
        const std::string key = item.key();
        const nlohmann::json &value = item.value();
        if (is_plugin_metadata_key(key)) continue;
        const std::string name = plugin_entry_of_key(prm, section, key);
        if (name.empty()) throw InputError(what + ": '" + key + "' is not a parameter of '" + model + "'");
        const std::string text = value.is_number()   ? exact_text(value.get<double>())
                                 : value.is_string() ? value.get<std::string>()
                                                     : value.dump();
        try
          {
            set_entry(prm, section + "/" + name, text);
          }
        catch (...)
          {
            throw InputError(what + ": '" + key + "' = " + value.dump() + " is not a valid value of '" + model +
                             "'s '" + name + "'");
          }
      }
    return it->second.create(*parameters);
  }
}  // namespace pscreep
