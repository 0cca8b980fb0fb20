// Every test program runs in a fresh temporary directory of its own, so that a test writes
// nowhere else, wherever it is started from (the build tree, the source tree, a user's home).
// The directory is removed when every test passed and kept, with its path printed, when one
// failed (or always, with PSCREEP_KEEP_TEST_DIRECTORY set).
#pragma once

#include <string>

namespace pscreep_test
{
  class TemporaryWorkingDirectory
  {
  public:
    /// Creates $TMPDIR/pscreep-<program>-XXXXXX and makes it the working directory. Under
    /// MPI (`collective`), rank 0 creates it and every rank enters the same one.
    TemporaryWorkingDirectory(const char *argv0, bool collective = false);
    /// Leaves it: removed if `passed`, else kept and named on stderr.
    void finish(bool passed);
    const std::string &path() const { return path_; }

  private:
    std::string path_, previous_;
    bool collective_;
  };
}  // namespace pscreep_test
