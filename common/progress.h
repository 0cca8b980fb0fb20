// Progress lines on stderr for long runs, at most one every few seconds of wall time:
//   chain: t = 3.2e+09 s  strain = 0.0712  wall 4.1 s  ETA 3.9 s                  (ProgressReporter)
//   equilibrium of 1250000 spheres: FIRE iteration 4200  max force 3.1e-04 N  ...  (SolveProgress)
#pragma once

#include <chrono>
#include <string>

namespace pscreep
{
  /// The wall-time clock of a progress reporter: when the next line is due.
  class ProgressClock
  {
  public:
    /// `interval_seconds` <= 0: never due.
    explicit ProgressClock(double interval_seconds);
    /// True (and the interval restarts) once `interval_seconds` have passed since the last due line.
    bool due();
    /// Since construction.
    double seconds() const;

  private:
    double interval_;
    std::chrono::steady_clock::time_point start_, last_;
  };

  class ProgressReporter
  {
  public:
    /// `label` starts each line; lines come at most every `interval_seconds` of wall time.
    explicit ProgressReporter(std::string label, double interval_seconds = 2.);
    /// `fraction_done` in [0, 1] drives the ETA (e.g. strain / stop strain).
    void update(double simulated_time, double strain, double fraction_done);
    /// Final line (always printed).
    void finish(double simulated_time, double strain);
    double wall_seconds() const { return clock_.seconds(); }

  private:
    std::string label_;
    ProgressClock clock_;
    void print(double t, double strain, double eta) const;
  };

  /// Progress from inside one long iterative solve (a FIRE relaxation or Newton on a large
  /// pack): a solve shorter than the interval prints nothing.
  class SolveProgress
  {
  public:
    /// `interval_seconds` <= 0: silent (e.g. every MPI rank but the first).
    SolveProgress(std::string label, double interval_seconds);
    /// After the residuals of `iteration` of `method` are known (forces in N).
    void iteration(const char *method, unsigned int iteration, double max_force, double box_residual, double target);

  private:
    std::string label_;
    ProgressClock clock_;
  };
}  // namespace pscreep
