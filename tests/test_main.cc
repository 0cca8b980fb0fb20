// main() of every GoogleTest program without a main of its own: the tests run in a fresh
// temporary directory (test_directory.h).
#include "test_directory.h"

#include <gtest/gtest.h>

int main(int argc, char **argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  pscreep_test::TemporaryWorkingDirectory directory(argv[0]);
  const int status = RUN_ALL_TESTS();
  directory.finish(status == 0);
  return status;
}
