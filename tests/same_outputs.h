// Two run directories hold the same outputs, file by file, except what records when and how
// long: every HDF5 dataset bitwise and every attribute (the creation time, the checksum over
// it and the parameters' comment lines aside), summary.json without its timings, parameters.prm
// without comment lines, every other file byte for byte. The kill/resume tests use it.
#pragma once

#include <gtest/gtest.h>
#include <hdf5.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace pscreep_test
{
  namespace same_outputs_detail
  {
    inline std::string read_file(const std::filesystem::path &p)
    {
      std::ifstream in(p, std::ios::binary);
      std::ostringstream s;
      s << in.rdbuf();
      return s.str();
    }

    inline std::string without_comment_lines(const std::string &text)
    {
      std::istringstream in(text);
      std::string out;
      for (std::string line; std::getline(in, line);)
        if (line.rfind("#", 0) != 0) out += line + "\n";
      return out;
    }

    // Every dataset (its bytes) and every attribute (its text) of an HDF5 file, by path.
    struct Content
    {
      std::map<std::string, std::vector<char>> datasets;
      std::map<std::string, std::string> attributes;
    };

    inline herr_t add_attribute(hid_t object, const char *name, const H5A_info_t *, void *data)
    {
      auto *out = static_cast<std::pair<std::string, Content *> *>(data);
      const std::string n(name);
      hid_t a = H5Aopen(object, name, H5P_DEFAULT);
      hid_t type = H5Aget_type(a);
      std::string value;
      if (H5Tget_class(type) == H5T_STRING && !H5Tis_variable_str(type))
        {
          value.resize(H5Tget_size(type));
          H5Aread(a, type, value.data());
        }
      else if (H5Tget_class(type) == H5T_STRING)
        {
          char *s = nullptr;
          H5Aread(a, type, &s);
          value = s ? s : "";
          H5free_memory(s);
        }
      H5Tclose(type);
      H5Aclose(a);
      if (n == "created_utc" || n == "content_checksum") return 0;
      out->second->attributes[out->first + "@" + n] = n == "parameters" ? without_comment_lines(value) : value;
      return 0;
    }

    inline herr_t add_object(hid_t file, const char *name, const H5O_info_t *info, void *data)
    {
      Content *c = static_cast<Content *>(data);
      const std::string path = std::string("/") + name;
      hid_t o = H5Oopen(file, name, H5P_DEFAULT);
      std::pair<std::string, Content *> target(path, c);
      H5Aiterate2(o, H5_INDEX_NAME, H5_ITER_NATIVE, nullptr, add_attribute, &target);
      if (info->type == H5O_TYPE_DATASET)
        {
          hid_t type = H5Dget_type(o), space = H5Dget_space(o);
          const std::size_t bytes = H5Tget_size(type) * static_cast<std::size_t>(H5Sget_simple_extent_npoints(space));
          std::vector<char> v(bytes);
          if (bytes > 0) H5Dread(o, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
          c->datasets[path] = v;
          H5Sclose(space);
          H5Tclose(type);
        }
      H5Oclose(o);
      return 0;
    }

    inline Content hdf5_content(const std::string &path)
    {
      Content c;
      hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
      if (f < 0) return c;
      H5Ovisit(f, H5_INDEX_NAME, H5_ITER_NATIVE, add_object, &c);
      H5Fclose(f);
      return c;
    }

    inline void erase_keys(nlohmann::json &j, const std::set<std::string> &keys)
    {
      if (!j.is_object()) return;
      for (const std::string &k : keys) j.erase(k);
      for (auto &v : j) erase_keys(v, keys);
    }
  }  // namespace same_outputs_detail

  /// EXPECTs that `a` and `b` hold the same files with the same content (see above); the
  /// summary keys in `timings` (at any depth) and the files named in `skip` are not compared.
  inline void expect_same_outputs(const std::string &a, const std::string &b, const std::set<std::string> &timings,
                                  const std::set<std::string> &skip = {})
  {
    namespace d = same_outputs_detail;
    namespace fs = std::filesystem;
    auto names = [&](const std::string &dir) {
      std::set<std::string> n;
      for (const auto &e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file() && !skip.count(e.path().filename().string()))
          n.insert(fs::relative(e.path(), dir).string());
      return n;
    };
    const std::set<std::string> in_a = names(a), in_b = names(b);
    EXPECT_EQ(in_a, in_b) << a << " and " << b << " hold other files";
    for (const std::string &name : in_a)
      {
        if (!in_b.count(name)) continue;
        const fs::path pa = fs::path(a) / name, pb = fs::path(b) / name;
        const std::string ext = pa.extension().string();
        if (ext == ".h5")
          {
            const d::Content ca = d::hdf5_content(pa.string()), cb = d::hdf5_content(pb.string());
            EXPECT_FALSE(ca.datasets.empty()) << name;
            EXPECT_EQ(ca.attributes, cb.attributes) << name;
            for (const auto &[path, bytes] : ca.datasets)
              EXPECT_TRUE(cb.datasets.count(path) && cb.datasets.at(path) == bytes) << name << ": " << path;
            EXPECT_EQ(ca.datasets.size(), cb.datasets.size()) << name;
          }
        else if (name == "summary.json" || ext == ".json")
          {
            nlohmann::json ja = nlohmann::json::parse(d::read_file(pa)), jb = nlohmann::json::parse(d::read_file(pb));
            d::erase_keys(ja, timings);
            d::erase_keys(jb, timings);
            EXPECT_EQ(ja, jb) << name;
          }
        else if (ext == ".prm")
          EXPECT_EQ(d::without_comment_lines(d::read_file(pa)), d::without_comment_lines(d::read_file(pb))) << name;
        else EXPECT_TRUE(d::read_file(pa) == d::read_file(pb)) << name << " differs";
      }
  }
}  // namespace pscreep_test
