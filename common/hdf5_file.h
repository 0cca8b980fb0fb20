// A small RAII wrapper of the HDF5 C API: datasets of doubles (1-D or 2-D, row-major) with
// a `units` attribute, string attributes, and reading back. Groups along a path are
// created as needed ("/time_series/grain_grain/a").
#pragma once

#include <hdf5.h>

#include <string>
#include <vector>

namespace pscreep
{
  class HDF5File
  {
  public:
    enum class Mode
    {
      create,
      read_only
    };
    HDF5File(const std::string &path, Mode mode);
    ~HDF5File();
    HDF5File(const HDF5File &) = delete;
    HDF5File &operator=(const HDF5File &) = delete;

    void write(const std::string &dataset, const std::vector<double> &values, const std::string &units);
    void write_matrix(const std::string &dataset, const std::vector<double> &row_major, std::size_t rows,
                      std::size_t cols, const std::string &units);
    void write_integers(const std::string &dataset, const std::vector<long long> &values);
    /// A string attribute on a group or dataset ("/" for the file).
    void write_attribute(const std::string &object, const std::string &name, const std::string &value);

    bool exists(const std::string &path) const;
    std::vector<double> read(const std::string &dataset) const;
    /// Row-major data and its shape (rows, cols); a 1-D dataset has cols = 1.
    std::vector<double> read_matrix(const std::string &dataset, std::size_t &rows, std::size_t &cols) const;
    std::vector<long long> read_integers(const std::string &dataset) const;
    std::string read_attribute(const std::string &object, const std::string &name) const;
    bool has_attribute(const std::string &object, const std::string &name) const;

  private:
    hid_t file_ = -1;
    std::string path_;
    void write_dataset(const std::string &dataset, hid_t type, const void *data, int rank, const hsize_t *dims,
                       const std::string &units);
  };
}  // namespace pscreep
