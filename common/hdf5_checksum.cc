#include "hdf5_checksum.h"

#include "input_error.h"
#include "text.h"

#include <hdf5.h>

#include <cstdio>
#include <stdexcept>
#include <vector>

namespace pscreep
{
  namespace
  {
    const char *const checksum_name = "content_checksum";

    struct Fnv1a
    {
      std::uint64_t h = 14695981039346656037ull;
      void add(const void *data, std::size_t n)
      {
        const auto *p = static_cast<const unsigned char *>(data);
        for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
      }
      void add(const std::string &s) { add(s.data(), s.size() + 1); }
    };

    // Bytes of a dataset or attribute as stored (its own type), with its shape.
    template <class Read>
    bool add_bytes(Fnv1a &hash, hid_t type, hid_t space, Read read)
    {
      const hssize_t n = H5Sget_simple_extent_npoints(space);
      const std::size_t size = H5Tget_size(type);
      if (n < 0 || size == 0) return false;
      const int rank = H5Sget_simple_extent_ndims(space);
      std::vector<hsize_t> dims(rank > 0 ? rank : 0);
      if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
      hash.add(dims.data(), dims.size() * sizeof(hsize_t));
      std::vector<unsigned char> bytes(std::size_t(n) * size);
      if (!bytes.empty() && read(bytes.data()) < 0) return false;
      hash.add(bytes.data(), bytes.size());
      return true;
    }

    struct Visit
    {
      Fnv1a hash;
      bool ok = true;
    };

    herr_t add_attribute(hid_t object, const char *name, const H5A_info_t *, void *data)
    {
      auto &v = *static_cast<Visit *>(data);
      if (std::string(name) == checksum_name) return 0;
      v.hash.add(std::string(name));
      const hid_t attr = H5Aopen(object, name, H5P_DEFAULT);
      const hid_t type = H5Aget_type(attr), space = H5Aget_space(attr);
      v.ok = v.ok && attr >= 0 && add_bytes(v.hash, type, space, [&](void *b) { return H5Aread(attr, type, b); });
      H5Sclose(space);
      H5Tclose(type);
      H5Aclose(attr);
      return v.ok ? 0 : -1;
    }

#if H5_VERSION_GE(1, 12, 0)
    using ObjectInfo = H5O_info2_t;
#define PSCREEP_H5OVISIT(f, op, data) H5Ovisit3(f, H5_INDEX_NAME, H5_ITER_INC, op, data, H5O_INFO_BASIC)
#else
    using ObjectInfo = H5O_info_t;
#define PSCREEP_H5OVISIT(f, op, data) H5Ovisit2(f, H5_INDEX_NAME, H5_ITER_INC, op, data, H5O_INFO_BASIC)
#endif

    herr_t add_object(hid_t root, const char *name, const ObjectInfo *info, void *data)
    {
      auto &v = *static_cast<Visit *>(data);
      v.hash.add(std::string(name));
      const hid_t object = H5Oopen(root, name, H5P_DEFAULT);
      if (object < 0) return v.ok = false, -1;
      hsize_t index = 0;
      if (H5Aiterate2(object, H5_INDEX_NAME, H5_ITER_INC, &index, add_attribute, data) < 0) v.ok = false;
      if (v.ok && info->type == H5O_TYPE_DATASET)
        {
          const hid_t type = H5Dget_type(object), space = H5Dget_space(object);
          v.ok = add_bytes(v.hash, type, space,
                           [&](void *b) { return H5Dread(object, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, b); });
          H5Sclose(space);
          H5Tclose(type);
        }
      H5Oclose(object);
      return v.ok ? 0 : -1;
    }

    std::string hex(std::uint64_t h)
    {
      char text[17];
      std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
      return text;
    }
  }  // namespace

  std::string fnv1a_hex(const std::string &bytes)
  {
    Fnv1a f;
    f.add(bytes.data(), bytes.size());
    return hex(f.h);
  }

  std::uint64_t hdf5_content_checksum(const std::string &path)
  {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    require_regular_file(path, "HDF5 file");
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file < 0) throw std::runtime_error("HDF5: cannot open file (missing or not HDF5) ('" + path + "')");
    Visit v;
    const herr_t status = PSCREEP_H5OVISIT(file, add_object, &v);
    H5Fclose(file);
    if (status < 0 || !v.ok) throw std::runtime_error("HDF5: cannot read the content of '" + path + "'");
    return v.hash.h;
  }

  void add_hdf5_content_checksum(const std::string &path)
  {
    const std::string value = hex(hdf5_content_checksum(path));
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    if (file < 0) throw std::runtime_error("HDF5: cannot open '" + path + "' to add its checksum");
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, value.size() + 1);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attr = H5Acreate2(file, checksum_name, type, space, H5P_DEFAULT, H5P_DEFAULT);
    const bool ok = attr >= 0 && H5Awrite(attr, type, value.c_str()) >= 0;
    if (attr >= 0) H5Aclose(attr);
    H5Sclose(space);
    H5Tclose(type);
    H5Fclose(file);
    if (!ok) throw std::runtime_error("HDF5: cannot write the checksum of '" + path + "'");
  }

  void verify_hdf5_content_checksum(const std::string &path, const std::string &what)
  {
    std::string stored;
    std::uint64_t actual = 0;
    try
      {
        actual = hdf5_content_checksum(path);
        const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
        if (H5Aexists(file, checksum_name) > 0)
          {
            const hid_t attr = H5Aopen(file, checksum_name, H5P_DEFAULT);
            const hid_t type = H5Aget_type(attr);
            stored.assign(H5Tget_size(type), '\0');
            if (H5Tget_class(type) != H5T_STRING || H5Aread(attr, type, stored.data()) < 0) stored.clear();
            H5Tclose(type);
            H5Aclose(attr);
            stored.resize(stored.find('\0') == std::string::npos ? stored.size() : stored.find('\0'));
          }
        H5Fclose(file);
      }
    catch (const InputError &e)
      {
        throw InputError(what + " cannot be read: " + e.what());
      }
    catch (const std::exception &)
      {
        throw InputError(what + " cannot be read (missing, truncated or not HDF5)");
      }
    if (stored.empty()) throw InputError(what + " has no content checksum (not written by this pscreep, or damaged)");
    if (stored != hex(actual)) throw InputError(what + " is corrupt: its content checksum does not match");
  }
}  // namespace pscreep
