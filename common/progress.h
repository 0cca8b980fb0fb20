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

namespace pscreep
{
  /// Progress from inside one long iterative solve (a FIRE relaxation or Newton on a large
  /// pack): at most one line on stderr every `interval_seconds` of wall time, so a solve shorter
  /// than the interval prints nothing:
  ///   equilibrium of 1250000 spheres: FIRE iteration 4200  max force 3.1e-04 N  box 2.0e-05 N  target 1.0e-06 N  wall 30.2 s
  class SolveProgress
  {
  public:
    /// `interval_seconds` <= 0: silent (e.g. every MPI rank but the first).
    SolveProgress(std::string label, double interval_seconds);
    /// After the residuals of `iteration` of `method` are known (forces in N).
    void iteration(const char *method, unsigned int iteration, double max_force, double box_residual,
                   double target);
    unsigned int lines_printed() const { return lines_; }

  private:
    std::string label_;
    double interval_;
    std::chrono::steady_clock::time_point start_, last_;
    unsigned int lines_ = 0;
  };
}  // namespace pscreep
