// The pscreep executable: the list of commands (the command registry) and main(). A new
// command is one make_*_command() line here; common/command.h parses the command line.
#include "../aggregate_dem/aggregate_command.h"
#include "../aggregate_dem/chain_command.h"
#include "../calibration/calibrate_command.h"
#include "analyze_command.h"
#include "../contact_fem/contact_command.h"
#include "../common/command.h"

#include <deal.II/base/mpi.h>

int main(int argc, char **argv)
{
  // MPI for `mpirun -np P pscreep calibrate`; one thread per rank keeps runs reproducible.
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::vector<std::unique_ptr<pscreep::Command>> commands;
  commands.push_back(pscreep::make_chain_command());
  commands.push_back(pscreep::make_aggregate_command());
  commands.push_back(pscreep::make_contact_command());
  commands.push_back(pscreep::make_calibrate_command());
  commands.push_back(pscreep::make_report_command());
  commands.push_back(pscreep::make_analyze_command());
  return pscreep::pscreep_main(argc, argv, commands);
}
