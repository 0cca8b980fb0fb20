// main() of a GoogleTest program whose tests are collective over MPI_COMM_WORLD (run by ctest
// under mpirun): every rank runs every test in one shared temporary directory
// (test_directory.h), and only rank 0 prints.
#pragma once

#include "test_directory.h"

#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ::testing::InitGoogleTest(&argc, argv);
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
    delete ::testing::UnitTest::GetInstance()->listeners().Release(
      ::testing::UnitTest::GetInstance()->listeners().default_result_printer());
  pscreep_test::TemporaryWorkingDirectory directory(argv[0], true);
  const int status = RUN_ALL_TESTS();
  directory.finish(status == 0);
  return status;
}
