// One progress line on stderr every few seconds of wall time for long runs:
//   chain: t = 3.2e+09 s  strain = 0.0712  wall 4.1 s  ETA 3.9 s
#pragma once

#include <chrono>
#include <string>

namespace pscreep
{
  class ProgressReporter
  {
  public:
    /// `label` starts each line; lines come at most every `interval_seconds` of wall time.
    explicit ProgressReporter(std::string label, double interval_seconds = 2.);
    /// `fraction_done` in [0, 1] drives the ETA (e.g. strain / stop strain).
    void update(double simulated_time, double strain, double fraction_done);
    /// Final line (always printed).
    void finish(double simulated_time, double strain);
    double wall_seconds() const;

  private:
    std::string label_;
    double interval_;
    std::chrono::steady_clock::time_point start_, last_;
    void print(double t, double strain, double eta) const;
  };
}  // namespace pscreep
