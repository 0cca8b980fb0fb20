#include "resume.h"

#include "hdf5_checksum.h"
#include "input_error.h"
#include "text.h"

#include <nlohmann/json.hpp>

#include <sstream>

namespace pscreep
{
  namespace
  {
    const char *const key_attribute = "parameters_key", *const step_attribute = "checkpoint_step";

    void erase_entry(nlohmann::json &tree, const std::string &path)
    {
      nlohmann::json *node = &tree;
      const std::vector<std::string> parts = split_list(path, '/');
      for (std::size_t i = 0; i + 1 < parts.size(); ++i)
        {
          if (!node->contains(parts[i])) return;
          node = &(*node)[parts[i]];
        }
      node->erase(parts.back());
    }
  }  // namespace

  std::string parameters_key(const dealii::ParameterHandler &prm, const std::vector<std::string> &continuations)
  {
    std::ostringstream json;
    prm.print_parameters(json, dealii::ParameterHandler::OutputStyle::ShortJSON);
    nlohmann::json tree = nlohmann::json::parse(json.str());
    for (const std::string &c : continuations) erase_entry(tree, c);
    return fnv1a_hex(tree.dump());
  }

  void write_checkpoint_identity(HDF5File &h5, const std::string &key, unsigned long step)
  {
    h5.write_attribute("/", key_attribute, key);
    h5.write_attribute("/", step_attribute, std::to_string(step));
  }

  void require_checkpoint_of(const std::string &path, const std::string &key)
  {
    const std::string what = "checkpoint '" + path + "'";
    verify_hdf5_content_checksum(path, what);
    const HDF5File h5(path, HDF5File::Mode::read_only);
    if (!h5.has_attribute("/", key_attribute))
      throw InputError(what + " does not say which parameters made it (written by an older version): start a new run");
    if (h5.read_attribute("/", key_attribute) != key)
      throw InputError(what + " was written by a run with other parameters than this directory's parameters.prm "
                              "(only later stops, a longer final time or more steps may change on a resume): "
                              "start a new run with --output");
  }

  std::string checkpoint_step(const std::string &path)
  {
    try
      {
        const HDF5File h5(path, HDF5File::Mode::read_only);
        return h5.has_attribute("/", step_attribute) ? h5.read_attribute("/", step_attribute) : "";
      }
    catch (const std::exception &)
      {
        return "";
      }
  }
}  // namespace pscreep
