// Preparation of a pack (docs/physics.md, section 6; docs/aggregate_dem.md):
//  1. jamming: from the loose cloud, the box shrinks by affine strain increments
//     (positions scaled with the box, then a strain-controlled FIRE relaxation), as a slow
//     compression would, until the equilibrium pressure exceeds the jamming pressure;
//  2. cycles: with Hertz contacts (a0 = 0), stress-controlled loading to p_max and unloading
//     to the unload pressure, in equal pressure increments, twice;
//  3. flats: at the final slightly loaded state every contact gets a0 = its contact radius and
//     h0 = its centre distance, which leaves the pack exactly stress-free yet rigid; from then
//     on a contact that first forms gets the new-contact a0.
#pragma once

#include "equilibrium.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace pscreep::aggregate_dem
{
  /// Section "Preparation".
  struct PreparationParameters
  {
    double jamming_strain_increment = 0.005;  // affine box strain per increment
    double jamming_pressure = 1e5;            // Pa: the pack counts as jammed above this
    double jamming_force_tolerance = 1e-4;    // N: equilibrium tolerance while still loose
    unsigned int jamming_iterations = 5000;   // FIRE iterations per loose increment
    double max_pressure = 120e6;              // p_max, Pa
    double unload_pressure = 1e6;             // "about zero", Pa
    unsigned int cycles = 2;
    unsigned int pressure_increments = 6;     // per loading or unloading branch
    double new_contact_flat_radius = 0.2e-6;  // a0 of contacts formed after preparation, m

    void add_parameters(dealii::ParameterHandler &prm);
    void validate() const;
  };

  /// One equilibrium of the preparation path.
  struct PreparationStage
  {
    std::string label;  // "jamming", "load 1", "unload 1", ...
    double pressure = 0., box_side = 0., porosity = 0.;
    unsigned int iterations = 0, relaxation_iterations = 0, contacts = 0;
  };

  struct PreparationResult
  {
    std::vector<PreparationStage> stages;
    unsigned int jamming_increments = 0;
    unsigned long equilibrium_iterations = 0;  // Newton
    unsigned long relaxation_iterations = 0;   // FIRE
    double jammed_box_side = 0.;               // m
    double final_pressure = 0.;                // Pa, of the state whose radii became a0
    unsigned int flats_assigned = 0;
    nlohmann::json to_json() const;
  };

  class PackPreparation
  {
  public:
    /// The equilibria by QuasiStaticEquilibrium with `equilibrium`.
    PackPreparation(const PreparationParameters &settings, const ContactLaw &law,
                    const EquilibriumParameters &equilibrium);
    /// The equilibria by the solvers `solver` makes (e.g. DistributedEquilibrium with `equilibrium`).
    PackPreparation(const PreparationParameters &settings, const ContactLaw &law,
                    const EquilibriumParameters &equilibrium, EquilibriumSolverFactory solver);
    /// Runs steps 1-3 on `pack` (a loose cloud); fills `memory` with the flats. Progress
    /// lines go to stderr when `verbose`.
    PreparationResult run(SpherePack &pack, ContactMemoryMap &memory, bool verbose = false);

    void jam(SpherePack &pack, PreparationResult &result);
    void cycle(SpherePack &pack, unsigned int cycle, PreparationResult &result);
    /// Step 3 alone: a0 = a, h0 = distance for every force-carrying (Hertz) contact.
    static unsigned int assign_flats(const SpherePack &pack, ContactMemoryMap &memory, const ContactLaw &hertz_law);
    /// The law after preparation (new contacts get the new-contact a0).
    ContactLaw law_after_preparation() const;

  private:
    PreparationParameters settings_;
    ContactLaw hertz_;
    EquilibriumSolverFactory make_solver_;
    double force_tolerance_;  // N, of the solvers
    bool verbose_ = false;
    void record(const std::string &label, const SpherePack &pack, const ContactMemoryMap &memory,
                const EquilibriumReport &rep, PreparationResult &result) const;
  };
}  // namespace pscreep::aggregate_dem
