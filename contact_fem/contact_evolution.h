// Part 2: pressure-solution evolution of one contact at constant normal force N.
//
// State: the thickness w(r) dissolved from the modelled grain at the surface nodes. Each
// step (backward Euler in w, fixed-point coupling of elasticity and film):
//   1. profile z_s = sphere(r) + w(r) - m, m = min(sphere + w) (lowest point of the unloaded grain);
//   2. elastic contact at force N (surface compliance + active set)   -> a, sigma_n(r), d;
//   3. film transport, eq. 4 on [0, a] with eq. 3                      -> c(r), J(r);
//   4. w^{n+1} = w^n + dt * share * J(w^{n+1}) / rho_s (share 1/2 between two grains, 1 on a wall).
// Delta u (dissolved) = approach_factor * (m - m(0)): the reduction of the unloaded centre
// distance h0 (docs/physics.md); flat radius a0 = sqrt(2 R m - m^2) (cap geometry). The time
// step is adaptive (StepController): the largest local increment is bounded by a fraction of
// a^2/R, the local error of backward Euler (dt/2 times the change of the rate over the step) by
// a tolerance, and the contraction factor of the fixed point by 0.4.
#pragma once

#include "contact_setup.h"
#include "film_diffusion.h"

#include "../common/parameters.h"

#include <functional>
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

  namespace contact_fem
  {
    struct EvolutionParameters
    {
      ContactGeometry geometry;
      Material material;
      MeshParameters mesh;
      ContactSolverParameters contact_solver;
      FilmTransportParameters film;

      double normal_force = 0.5;   // N, N
      double temperature = 873.;   // K
      double retardation_fr = 1.;  // f_r

      double max_increment = 2e-3;        // largest local dissolved increment per step / (a^2 / R)
      double error_tolerance = 2e-4;      // BE local error per step / (a^2 / R)
      double initial_time_step = 0.;      // s (0: from the increment bound)
      double stop_delta_u = 0.1;          // stop when Delta u / R reaches this
      double stop_contact_radius = 0.75;  // or when a / R reaches this (the refined zone ends at 0.8 R)
      double final_time = 1e16;           // s
      unsigned int max_steps = 20000;
      unsigned int max_fixed_point_iterations = 30;
      double fixed_point_tolerance = 1e-8;               // change of w between iterations / (a^2/R)
      double remesh_fraction = 0.7;                      // re-mesh when a > this fraction of the refined zone
      unsigned int checkpoint_interval = 25;             // accepted steps between checkpoints
      NumberList profile_times;                          // s
      NumberList profile_delta_u{"0, 0.01, 0.03, 0.1"};  // Delta u / R

      /// Binds "Evolution", "Film transport", "Time stepping" and "Output" (the other sections
      /// are bound by their own structs).
      void add_parameters(dealii::ParameterHandler &prm);
      void validate() const;
    };

    /// One value per accepted step (index 0: the initial state).
    struct EvolutionSeries
    {
      std::vector<double> time;              // s
      std::vector<double> delta_u;           // dissolved Delta u, m
      std::vector<double> elastic_approach;  // Delta h (elastic, of the family), m
      std::vector<double> convergence;       // centre convergence since t = 0: Delta u + change of Delta h, m
      std::vector<double> contact_radius;    // a, m
      std::vector<double> flat_radius;       // a0, m
      std::vector<double> mean_stress;       // N / (pi a^2), Pa
      std::vector<double> delta_u_rate;      // d(Delta u)/dt over the last step, m/s
      std::vector<double> fem_rate;          // integral of J dA / (rho_s pi a^2), m/s
      std::vector<double> eq7_rate;          // eq. 7 (default coefficients) with this a and N, m/s
      std::vector<double> rate_ratio;        // fem_rate / eq7_rate
      std::vector<double> time_step;         // s (0 at index 0)
      std::vector<double> active_set_iterations, newton_iterations, fixed_point_iterations;
      std::vector<double> max_driving_force;  // max Omega sigma_n / kT
      std::vector<double> contact_nodes;      // nodes in contact

      std::size_t size() const { return time.size(); }
      /// Every series with its name and units, for output and checkpoints.
      std::vector<std::pair<std::string, std::vector<double> *>> columns();
      static std::string units(const std::string &name);
    };

    struct ProfileSnapshot
    {
      double time = 0., delta_u = 0.;
      std::vector<double> r, sigma_n, c, J, surface_profile, dissolved;  // m, Pa, -, kg/m^2/s, m, m
    };

    struct EvolutionResult
    {
      EvolutionSeries series;
      std::vector<ProfileSnapshot> profiles;
      std::string stop_reason;
      unsigned int steps = 0, rejected_steps = 0, remeshes = 0;
      unsigned int surface_updates = 0;  // compliances of the dissolved grain (Mesh/Follow dissolved surface)
      double wall_seconds = 0.;
    };

    /// The solver: run() integrates from the initial contact (or a checkpoint) to the stop
    /// criterion. The calibration can call it directly; the command adds files around it.
    class ContactEvolution
    {
    public:
      explicit ContactEvolution(const EvolutionParameters &parameters);
      ~ContactEvolution();

      /// Writes a checkpoint (HDF5) every few steps and before a ConvergenceError is thrown,
      /// carrying `key`, the parameters' (common/resume.h).
      void set_checkpoint_file(const std::string &file, const std::string &key = "")
      {
        checkpoint_file = file;
        parameters_key = key;
      }
      /// Continue from this checkpoint instead of the initial contact.
      void resume_from(const std::string &file) { resume_file = file; }
      /// Called at each profile snapshot with the snapshot index and a VTU file writer.
      void set_snapshot_callback(std::function<void(unsigned int, const std::function<void(const std::string &)> &)> f)
      {
        snapshot_callback = std::move(f);
      }
      void set_progress(ProgressReporter *p) { progress = p; }

      EvolutionResult run();

    private:
      class Implementation;
      const EvolutionParameters parameters;
      std::string checkpoint_file, parameters_key, resume_file;
      std::function<void(unsigned int, const std::function<void(const std::string &)> &)> snapshot_callback;
      ProgressReporter *progress = nullptr;
    };

    /// /time_series/<name> and /profiles/<k>/<field> (each with units) of a result.
    void write_evolution_datasets(pscreep::HDF5File &h5, EvolutionResult &result);

    /// Convenience for the calibration: one evolution from a parameter struct, in memory.
    EvolutionResult run_contact_evolution(const EvolutionParameters &parameters);
  }  // namespace contact_fem
}  // namespace pscreep
