// Pressure-solution creep of a prepared pack at constant stress and temperature on a loading
// path (isostatic by default; loading_path.h) (docs/physics.md, section 6). The state is the dissolved thickness Delta u of every remembered contact;
// d(Delta u)/dt = RateLaw::convergence_rate_at_flat(N, a, a0) (eq. 7, the same code path as the chain)
// with (N, a) from a stress-controlled equilibrium solved at every stage of the embedded
// Bogacki-Shampine pair (CreepIntegrator), always from the last accepted state so that a
// stage result depends only on its inputs (bitwise restarts). h0 and a0 follow Delta u by the
// exact cap geometry (ContactMemoryMap). A contact that first carries force during a step
// acts with the new-contact a0 and Delta u = 0; after the step it gets a memory and joins
// the state vector (the integrator is restored with the grown state).
#pragma once

#include "../common/creep_conditions.h"
#include "../common/creep_integrator.h"
#include "equilibrium.h"
#include "loading_path.h"
#include "pack_statistics.h"

#include "../common/parameters.h"
#include "../common/rate_law.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace pscreep
{
  class HDF5File;
  class ProgressReporter;
}  // namespace pscreep

namespace pscreep::aggregate_dem
{
  /// Section "Creep".
  struct CreepParameters
  {
    double confining_pressure = 80e6;     // p_c, Pa
    double temperature = 873.;            // T, K
    double retardation = 1.;              // f_r
    unsigned int loading_increments = 4;  // prepared (stress-free) -> p_c
    double stop_porosity = 0.15;
    double stop_strain = 0.5;
    double final_time = 1e18;  // s
    unsigned long max_steps = 100000;
    NumberList report_strains{"0.01, 0.02, 0.05, 0.1"};
    NumberList report_porosities{"0.3, 0.25, 0.2, 0.15"};
    CreepIntegrator::Parameters integrator;  // rms norm, relative tolerance 1e-3, absolute 1e-10 m
    unsigned int checkpoint_interval = 10;   // accepted steps; 0: never
    unsigned int snapshot_interval = 0;      // accepted steps; 0: only initial and final
    bool vtp_snapshots = false;

    CreepParameters();
    void add_parameters(dealii::ParameterHandler &prm);
    void validate() const;
  };

  /// The time series of a run (one entry per accepted step, plus t = 0 and the stop time).
  struct CreepSeries
  {
    std::map<std::string, std::vector<double>> columns;
    static const std::vector<std::pair<std::string, std::string>> &names_and_units();
    /// `strain`: per axis; the axial one (z) is the "strain" column.
    void push(double t, const Eigen::Vector3d &strain, double volumetric_strain, double dt, unsigned int iterations,
              unsigned long new_contacts, const PackStatistics &s);
    std::size_t size() const { return columns.at("time").size(); }
    double last(const std::string &c) const { return columns.at(c).back(); }
  };

  class AggregateCreep
  {
  public:
    /// `pack` and `memory`: the prepared, stress-free pack (possibly scaled); the equilibria
    /// by QuasiStaticEquilibrium with `equilibrium`.
    AggregateCreep(const SpherePack &pack, const ContactMemoryMap &memory, const ContactLaw &law,
                   const EquilibriumParameters &equilibrium, const RateLaw &rate_law, const ContactKinetics &kinetics,
                   const CreepParameters &settings, const LoadingParameters &loading = {});
    /// The same with another equilibrium solver (e.g. DistributedEquilibrium: then every rank
    /// runs the same AggregateCreep on the same whole pack, and only the solves are spread).
    AggregateCreep(const SpherePack &pack, const ContactMemoryMap &memory, const ContactLaw &law,
                   std::unique_ptr<CreepEquilibrium> equilibrium, const RateLaw &rate_law,
                   const ContactKinetics &kinetics, const CreepParameters &settings,
                   const LoadingParameters &loading = {});

    /// Loads the pack to p_c and records t = 0.
    void setup();
    /// Continues from a checkpoint file instead of setup().
    void restore(const std::string &checkpoint_file);
    /// What every checkpoint carries besides the state: the key of the run's parameters
    /// (common/resume.h) and `record`, the run's facts from before the creep that its summary
    /// reports (restored with the checkpoint).
    void set_run_record(const std::string &parameters_key, const nlohmann::json &record)
    {
      parameters_key_ = parameters_key;
      run_record_ = record;
    }
    const nlohmann::json &run_record() const { return run_record_; }
    bool resumed() const { return resumed_; }
    /// Steps until a stop criterion; checkpoints go to `checkpoint_file` (if not empty),
    /// snapshots to `snapshot` (a callback given the step number).
    void run(const std::string &checkpoint_file, ProgressReporter *progress,
             const std::function<void(const std::string &name)> &snapshot);

    void write_time_series(HDF5File &h5, const std::string &group) const;
    nlohmann::json summary() const;
    /// Geometry, T, p_c, f_r and the pack's mean radius: summary.json's "conditions".
    CreepConditions conditions() const;

    const SpherePack &pack() const { return pack_; }
    const ContactMemoryMap &memory() const { return memory_; }
    const CreepSeries &series() const { return series_; }
    const std::string &stop_reason() const { return stop_reason_; }
    std::vector<ContactForce> contacts() const { return find_contacts(pack_, memory_, law_); }

  private:
    SpherePack pack_;  // the last accepted equilibrium (warm start of every stage)
    ContactMemoryMap memory_;
    ContactLaw law_;
    std::unique_ptr<CreepEquilibrium> equilibrium_;
    const RateLaw &rate_law_;
    ContactKinetics kinetics_;
    CreepParameters settings_;
    LoadingParameters loading_;
    unsigned long kill_after_steps_;  // test hook PSCREEP_TEST_KILL_AFTER_STEPS (0: never)
    CreepIntegrator integrator_;

    Eigen::Vector3d box0_ = Eigen::Vector3d::Zero();  // box lengths at the start of the creep (loaded), m
    unsigned long new_contacts_ = 0, equilibrium_iterations_ = 0;
    unsigned int step_iterations_ = 0;
    SpherePack stage_pack_;  // equilibrium of the last rate evaluation
    CreepSeries series_;
    std::map<double, double> time_at_strain_, time_at_porosity_;
    std::string stop_reason_;
    std::string parameters_key_;
    nlohmann::json run_record_ = nlohmann::json::object();
    bool resumed_ = false;  // restored from a checkpoint: the initial state is the earlier run's

    void rates(double t, const std::vector<double> &delta_u, std::vector<double> &dydt);
    /// d(Delta u)/dt of every remembered contact at the equilibrium `p` (eq. 7).
    void contact_rates(const SpherePack &p, std::vector<double> &dydt) const;
    /// Equilibrium at Delta u from the accepted state; returns its pack.
    SpherePack equilibrium_at(const std::vector<double> &delta_u, double t);
    /// L_z at time t on the strain-rate path: L_z0 (1 - rate t).
    double axial_length_at(double t) const { return box0_[2] * (1. - loading_.axial_strain_rate * t); }
    /// The axial strain 1 - L_z / L_z0 (the cube's linear strain; compression positive).
    double strain_of(const SpherePack &p) const { return 1. - p.box[2] / box0_[2]; }
    /// 1 - L_a / L_a0 per axis.
    Eigen::Vector3d axis_strain_of(const SpherePack &p) const
    {
      return Eigen::Vector3d::Ones() - p.box.cwiseQuotient(box0_);
    }
    double porosity_of(const SpherePack &p) const;
    void record(double t, double dt, const SpherePack &p);
    void locate_reports(double e0, double phi0, double e1, double phi1);
    void write_checkpoint(const std::string &path) const;
    /// The solver's work counters from a checkpoint, matched by name (a checkpoint of another
    /// solver, e.g. written on one rank and resumed on several, shares none: they restart at 0).
    void restore_work_counters(const HDF5File &h5, const std::string &what);
  };
}  // namespace pscreep::aggregate_dem
