// `pscreep calibrate <file.prm>`: the case matrix of contact-FEM evolutions (cached, MPI
// parallel, resumable), the fit of eq. 7, the calibrated law file and the error report.
// `pscreep report <calibration dir>`: the error report again from the cached cases.
#pragma once

#include "../common/command.h"

#include <memory>

namespace pscreep::calibration
{
  std::unique_ptr<Command> make_calibrate_command();
  std::unique_ptr<Command> make_report_command();
}  // namespace pscreep::calibration
