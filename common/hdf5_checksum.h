// A checksum of the content of an HDF5 file (every dataset's bytes and every attribute,
// with their paths), stored as the root attribute `content_checksum`. Files that pscreep
// reads back (checkpoints, prepared packs, cached calibration cases) carry it, so that a
// flipped byte or a truncated series is an input error instead of a silently wrong resume.
#pragma once

#include <cstdint>
#include <string>

namespace pscreep
{
  /// FNV-1a (64 bit) of `bytes` as 16 hex digits: the hash of these checksums, for other keys too.
  std::string fnv1a_hex(const std::string &bytes);
  /// FNV-1a (64 bit) of the file's content in a fixed order; the checksum attribute excluded.
  std::uint64_t hdf5_content_checksum(const std::string &path);
  /// Computes the checksum of the closed file at `path` and stores it in the file.
  void add_hdf5_content_checksum(const std::string &path);
  /// Throws InputError("<what> ...") if the file cannot be opened, has no checksum or a wrong one.
  void verify_hdf5_content_checksum(const std::string &path, const std::string &what);
}  // namespace pscreep
