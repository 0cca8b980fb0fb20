#include "plugin_json.h"

#include <cctype>
#include <sstream>

namespace pscreep
{
  std::string plugin_json_key(const std::string &entry)
  {
    std::string key = entry;
    for (char &c : key) c = c == ' ' ? '_' : char(std::tolower(static_cast<unsigned char>(c)));
    return key;
  }

  std::string plugin_entry_of_key(dealii::ParameterHandler &prm, const std::string &section, const std::string &key)
  {
    std::ostringstream s;
    prm.print_parameters(s, dealii::ParameterHandler::OutputStyle::ShortJSON);
    const nlohmann::json all = nlohmann::json::parse(s.str());
    if (!all.contains(section)) return "";
    for (const auto &item : all[section].items())
      if (!item.value().is_object() && plugin_json_key(item.key()) == key) return item.key();
    return "";
  }

  nlohmann::json plugin_json(const std::string &name, const PluginParameterValues &parameters)
  {
    nlohmann::json j = {{"model", name}};
    for (const auto &[entry, value] : parameters) j[plugin_json_key(entry)] = value;
    return j;
  }

  bool is_plugin_metadata_key(const std::string &key)
  {
    const std::string suffix = "_error";
    return key == "model" || key == "fitted" ||
           (key.size() > suffix.size() && key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0);
  }
}  // namespace pscreep
