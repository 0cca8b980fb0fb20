#include "hdf5_file.h"

#include "text.h"

#include <stdexcept>

namespace pscreep
{
  namespace
  {
    [[noreturn]] void fail(const std::string &what, const std::string &path)
    {
      throw std::runtime_error("HDF5: " + what + " ('" + path + "')");
    }

    // Creates the intermediate groups of "/a/b/c" (so "c" can be created below "/a/b").
    hid_t link_create_plist()
    {
      const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
      H5Pset_create_intermediate_group(lcpl, 1);
      return lcpl;
    }
  }  // namespace

  HDF5File::HDF5File(const std::string &path, Mode mode) : path_(path)
  {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // our own errors, no HDF5 stack dumps
    if (mode == Mode::read_only) require_regular_file(path, "HDF5 file");
    if (mode == Mode::create) file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    else file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file_ < 0) fail(mode == Mode::create ? "cannot create file" : "cannot open file (missing or not HDF5)", path);
  }

  HDF5File::~HDF5File()
  {
    if (file_ >= 0) H5Fclose(file_);
  }

  void HDF5File::write_dataset(const std::string &dataset, hid_t type, const void *data, int rank, const hsize_t *dims,
                               const std::string &units)
  {
    const hid_t space = H5Screate_simple(rank, dims, nullptr);
    const hid_t lcpl = link_create_plist();
    const hid_t set = H5Dcreate2(file_, dataset.c_str(), type, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
    H5Pclose(lcpl);
    H5Sclose(space);
    if (set < 0) fail("cannot create dataset " + dataset, path_);
    const bool empty = [&] {
      for (int i = 0; i < rank; ++i)
        if (dims[i] == 0) return true;
      return false;
    }();
    if (!empty && H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
      {
        H5Dclose(set);
        fail("cannot write dataset " + dataset, path_);
      }
    H5Dclose(set);
    if (!units.empty()) write_attribute(dataset, "units", units);
  }

  void HDF5File::write(const std::string &dataset, const std::vector<double> &values, const std::string &units)
  {
    const hsize_t dims[1] = {values.size()};
    write_dataset(dataset, H5T_NATIVE_DOUBLE, values.data(), 1, dims, units);
  }

  void HDF5File::write_matrix(const std::string &dataset, const std::vector<double> &row_major, std::size_t rows,
                              std::size_t cols, const std::string &units)
  {
    if (row_major.size() != rows * cols) fail("matrix size mismatch for " + dataset, path_);
    const hsize_t dims[2] = {rows, cols};
    write_dataset(dataset, H5T_NATIVE_DOUBLE, row_major.data(), 2, dims, units);
  }

  void HDF5File::write_integers(const std::string &dataset, const std::vector<long long> &values)
  {
    const hsize_t dims[1] = {values.size()};
    write_dataset(dataset, H5T_NATIVE_LLONG, values.data(), 1, dims, "");
  }

  void HDF5File::write_attribute(const std::string &object, const std::string &name, const std::string &value)
  {
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, value.size() + 1);
    H5Tset_strpad(type, H5T_STR_NULLTERM);
    const hid_t space = H5Screate(H5S_SCALAR);
    if (H5Aexists_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT) > 0)
      H5Adelete_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT);
    const hid_t attr =
      H5Acreate_by_name(file_, object.c_str(), name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Sclose(space);
    if (attr < 0)
      {
        H5Tclose(type);
        fail("cannot create attribute " + name + " on " + object, path_);
      }
    H5Awrite(attr, type, value.c_str());
    H5Aclose(attr);
    H5Tclose(type);
  }

  bool HDF5File::exists(const std::string &path) const
  {
    // Check every prefix: H5Lexists fails on a missing intermediate group.
    std::size_t pos = 0;
    while ((pos = path.find('/', pos + 1)) != std::string::npos)
      if (H5Lexists(file_, path.substr(0, pos).c_str(), H5P_DEFAULT) <= 0) return false;
    return H5Lexists(file_, path.c_str(), H5P_DEFAULT) > 0;
  }

  std::vector<double> HDF5File::read_matrix(const std::string &dataset, std::size_t &rows, std::size_t &cols) const
  {
    if (!exists(dataset)) fail("missing dataset " + dataset, path_);
    const hid_t set = H5Dopen2(file_, dataset.c_str(), H5P_DEFAULT);
    const hid_t space = H5Dget_space(set);
    const int rank = H5Sget_simple_extent_ndims(space);
    hsize_t dims[2] = {0, 1};
    if (rank < 1 || rank > 2)
      {
        H5Sclose(space);
        H5Dclose(set);
        fail("unexpected rank of dataset " + dataset, path_);
      }
    H5Sget_simple_extent_dims(space, dims, nullptr);
    H5Sclose(space);
    rows = dims[0];
    cols = rank == 2 ? dims[1] : 1;
    std::vector<double> data(rows * cols);
    if (!data.empty() && H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
      {
        H5Dclose(set);
        fail("cannot read dataset " + dataset, path_);
      }
    H5Dclose(set);
    return data;
  }

  std::vector<double> HDF5File::read(const std::string &dataset) const
  {
    std::size_t rows, cols;
    return read_matrix(dataset, rows, cols);
  }

  std::vector<long long> HDF5File::read_integers(const std::string &dataset) const
  {
    if (!exists(dataset)) fail("missing dataset " + dataset, path_);
    const hid_t set = H5Dopen2(file_, dataset.c_str(), H5P_DEFAULT);
    const hid_t space = H5Dget_space(set);
    const hssize_t n = H5Sget_simple_extent_npoints(space);
    H5Sclose(space);
    std::vector<long long> data(n);
    if (n > 0 && H5Dread(set, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
      {
        H5Dclose(set);
        fail("cannot read dataset " + dataset, path_);
      }
    H5Dclose(set);
    return data;
  }

  bool HDF5File::has_attribute(const std::string &object, const std::string &name) const
  {
    return exists(object) && H5Aexists_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT) > 0;
  }

  std::string HDF5File::read_attribute(const std::string &object, const std::string &name) const
  {
    if (H5Aexists_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT) <= 0)
      fail("missing attribute " + name + " on " + object, path_);
    const hid_t attr = H5Aopen_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
    const hid_t type = H5Aget_type(attr);
    const std::size_t size = H5Tget_size(type);
    std::string value(size, '\0');
    H5Aread(attr, type, value.data());
    H5Tclose(type);
    H5Aclose(attr);
    value.resize(value.find('\0') == std::string::npos ? size : value.find('\0'));
    return value;
  }
}  // namespace pscreep
