// What keeps a resume the same run: a checkpoint carries the key of the parameters that made
// it and is refused against any other; a resume may change only its command's continuations
// (later stops, a longer final time, more steps), and parameters.prm records them.
#pragma once

#include "hdf5_file.h"

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace pscreep
{
  /// FNV-1a (64 bit, hex) of every parameter value except the `continuations` ("Section/Name").
  std::string parameters_key(const dealii::ParameterHandler &prm, const std::vector<std::string> &continuations);

  /// Stores the key and the accepted step count as root attributes of an open checkpoint.
  void write_checkpoint_identity(HDF5File &h5, const std::string &parameters_key, unsigned long step);
  /// Throws InputError unless the checkpoint at `path` (checksum verified) carries `parameters_key`.
  void require_checkpoint_of(const std::string &path, const std::string &parameters_key);
  /// The accepted step count a checkpoint was written at (empty if it does not say).
  std::string checkpoint_step(const std::string &path);
}  // namespace pscreep
