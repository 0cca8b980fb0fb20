// The pscreep executable. calibration/ sits at the top of the dependency graph (it uses
// contact_fem and aggregate_dem), so the driver that registers every command lives here.
#include "../aggregate_dem/aggregate_command.h"
#include "../aggregate_dem/chain_command.h"
#include "../contact_fem/contact_command.h"
#include "../common/command.h"

int main(int argc, char **argv)
{
  std::vector<std::unique_ptr<pscreep::Command>> commands;
  commands.push_back(pscreep::make_chain_command());
  commands.push_back(pscreep::make_aggregate_command());
  commands.push_back(pscreep::make_contact_command());
  return pscreep::pscreep_main(argc, argv, commands);
}
