#include "run_manifest.h"

#include "hdf5_checksum.h"
#include "text.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace pscreep
{
  namespace fs = std::filesystem;

  const char *const manifest_name = ".pscreep-manifest.json";
  const char *const lock_name = ".pscreep-lock";
  const char *const undo_prefix = ".pscreep-undo-";

  bool is_bookkeeping(const std::string &name)
  {
    return name == manifest_name || name == lock_name || name == ".pscreep-manifest.json.tmp" ||
           name.rfind(undo_prefix, 0) == 0;
  }

  std::optional<RunManifest> read_manifest(const fs::path &directory)
  {
    const fs::path path = directory / manifest_name;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return std::nullopt;
    try
      {
        const nlohmann::json j = nlohmann::json::parse(read_text_file(path.string()));
        RunManifest m;
        m.command = j.at("command").get<std::string>();
        m.state = j.at("state").get<std::string>();
        m.parameters = j.at("parameters");
        m.parameters_key = j.at("parameters_key").get<std::string>();
        m.entries = j.at("entries").get<std::vector<std::string>>();
        if (m.parameters_key != fnv1a_hex(m.parameters.dump())) return std::nullopt;
        return m;
      }
    catch (const std::exception &)
      {
        return std::nullopt;
      }
  }

  void write_manifest(const fs::path &directory, RunManifest m)
  {
    std::sort(m.entries.begin(), m.entries.end());
    m.entries.erase(std::unique(m.entries.begin(), m.entries.end()), m.entries.end());
    const nlohmann::json j = {{"command", m.command},
                              {"state", m.state},
                              {"parameters_key", m.parameters_key},
                              {"parameters", m.parameters},
                              {"entries", m.entries}};
    const fs::path path = directory / manifest_name, tmp = directory / (std::string(manifest_name) + ".tmp");
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      out << j.dump(1) << "\n";
      out.flush();
      if (!out) throw std::runtime_error("cannot write '" + tmp.string() + "' (disk full?)");
    }
    fs::rename(tmp, path);
  }

  namespace
  {
    void collect(const fs::path &root, const fs::path &dir, std::vector<std::string> &out)
    {
      std::error_code ec;
      for (const auto &e : fs::directory_iterator(dir, ec))
        {
          const std::string name = e.path().filename().string();
          if (is_bookkeeping(name)) continue;
          const std::string rel = fs::relative(e.path(), root, ec).generic_string();
          if (e.is_directory(ec) && !e.is_symlink(ec))
            {
              if (fs::exists(e.path() / manifest_name, ec)) out.push_back(rel + "/");
              else collect(root, e.path(), out);
            }
          else out.push_back(rel);
        }
    }

    void remove_empty_directories(const fs::path &dir, const fs::path &root)
    {
      std::error_code ec;
      for (const auto &e : fs::directory_iterator(dir, ec))
        if (e.is_directory(ec) && !e.is_symlink(ec)) remove_empty_directories(e.path(), root);
      if (dir != root && fs::is_empty(dir, ec)) fs::remove(dir, ec);
    }
  }  // namespace

  std::vector<std::string> directory_entries(const fs::path &directory)
  {
    std::vector<std::string> out;
    collect(directory, directory, out);
    std::sort(out.begin(), out.end());
    return out;
  }

  void remove_entries(const fs::path &directory, const std::vector<std::string> &entries)
  {
    std::error_code ec;
    for (const std::string &e : entries)
      {
        const fs::path p = directory / e;
        if (!e.empty() && e.back() == '/')
          {
            const fs::path nested = directory / e.substr(0, e.size() - 1);
            if (const auto m = read_manifest(nested)) remove_entries(nested, m->entries);
            fs::remove(nested / manifest_name, ec);
            std::error_code ignore;
            for (const auto &f : fs::directory_iterator(nested, ignore))
              if (is_bookkeeping(f.path().filename().string())) fs::remove_all(f.path(), ec);
            remove_empty_directories(nested, directory);
          }
        else if (fs::is_regular_file(fs::symlink_status(p, ec)) || fs::is_symlink(fs::symlink_status(p, ec)))
          fs::remove(p, ec);
      }
    remove_empty_directories(directory, directory);
  }

  namespace
  {
    void difference(const nlohmann::json &a, const nlohmann::json &b, const std::string &path, std::string &out)
    {
      if (!out.empty() || a == b) return;
      if (a.is_object() && b.is_object())
        {
          for (auto it = a.begin(); it != a.end() && out.empty(); ++it)
            difference(it.value(), b.contains(it.key()) ? b[it.key()] : nlohmann::json(),
                       path.empty() ? it.key() : path + "/" + it.key(), out);
          for (auto it = b.begin(); it != b.end() && out.empty(); ++it)
            if (!a.contains(it.key()))
              difference(nlohmann::json(), it.value(), path.empty() ? it.key() : path + "/" + it.key(), out);
          return;
        }
      const auto text = [](const nlohmann::json &v) {
        return v.is_null() ? std::string("(none)") : v.is_string() ? v.get<std::string>() : v.dump();
      };
      out = (path.empty() ? std::string("parameters") : path) + " = " + text(a) + " there, " + text(b) + " here";
    }
  }  // namespace

  std::string first_difference(const nlohmann::json &earlier, const nlohmann::json &now)
  {
    std::string out;
    difference(earlier, now, "", out);
    return out;
  }
}  // namespace pscreep
