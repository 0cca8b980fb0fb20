#include "preparation.h"

#include "pack_statistics.h"

#include "../common/input_error.h"
#include "../common/physical_ranges.h"
#include "../common/parameters.h"

#include <deal.II/base/parameter_handler.h>

#include <cmath>
#include <iostream>

namespace pscreep::aggregate_dem
{
  void PreparationParameters::add_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;
    prm.enter_subsection("Preparation");
    add_parameter(prm, "Jamming strain increment", jamming_strain_increment, "-",
                  "Affine box strain per increment while the loose cloud is compressed to jamming.", Double());
    add_parameter(prm, "Jamming pressure", jamming_pressure, "Pa",
                  "The pack counts as jammed when the equilibrium wall pressure exceeds this.", Double());
    add_parameter(prm, "Jamming force tolerance", jamming_force_tolerance, "N",
                  "Equilibrium tolerance of the increments before jamming (loose states).", Double());
    add_parameter(prm, "Jamming iterations per increment", jamming_iterations, "-",
                  "FIRE iterations an increment of the loose cloud may relax before the next one.",
                  Integer(1, 10000000));
    add_parameter(prm, "Maximum pressure", max_pressure, "Pa", "p_max of the compress/unload cycles (Hertz contacts).",
                  Double());
    add_parameter(prm, "Unload pressure", unload_pressure, "Pa",
                  "'About zero': the cycles unload to this pressure; its contact radii become a0.", Double());
    add_parameter(prm, "Number of cycles", cycles, "-", "Compress/unload cycles.", Integer(1));
    add_parameter(prm, "Pressure increments", pressure_increments, "-",
                  "Equal pressure increments per loading or unloading branch (stress control).", Integer(1));
    add_parameter(prm, "New contact flat radius", new_contact_flat_radius, "m",
                  "a0 of a contact that first forms after the preparation (spec: 0.2 um).", Double());
    prm.leave_subsection();
  }

  void PreparationParameters::validate() const
  {
    // Bounds on the work of the preparation loops (a count of 2^31 or a strain step of 1e-12 never ends).
    if (!(jamming_strain_increment >= 1e-4 && jamming_strain_increment < 0.1))
      throw_out_of_range("Preparation/Jamming strain increment", jamming_strain_increment, "in [1e-4, 0.1)");
    require_count("Preparation/Number of cycles", cycles, 100);
    require_count("Preparation/Pressure increments", pressure_increments, 1000);
    require_count("Preparation/Jamming iterations per increment", jamming_iterations, 10000);
    require_positive("Preparation/Jamming pressure", jamming_pressure, "Pa");
    require_positive("Preparation/Jamming force tolerance", jamming_force_tolerance, "N");
    require_pressure("Preparation/Maximum pressure", max_pressure);
    require_positive("Preparation/Unload pressure", unload_pressure, "Pa");
    if (!(unload_pressure < max_pressure))
      throw_out_of_range("Preparation/Unload pressure", unload_pressure,
                         "< Preparation/Maximum pressure = " + std::to_string(max_pressure) + " Pa");
    if (!(jamming_pressure < max_pressure))
      throw_out_of_range("Preparation/Jamming pressure", jamming_pressure, "< Preparation/Maximum pressure");
    if (!(new_contact_flat_radius >= 0.))
      throw_out_of_range("Preparation/New contact flat radius", new_contact_flat_radius, ">= 0 m");
  }

  nlohmann::json PreparationResult::to_json() const
  {
    nlohmann::json path = nlohmann::json::array();
    for (const auto &s : stages)
      path.push_back({{"stage", s.label},
                      {"pressure", s.pressure},
                      {"box_side", s.box_side},
                      {"porosity", s.porosity},
                      {"iterations", s.iterations},
                      {"relaxation_iterations", s.relaxation_iterations},
                      {"contacts", s.contacts}});
    return {{"jamming_increments", jamming_increments},
            {"jammed_box_side", jammed_box_side},
            {"equilibrium_iterations", equilibrium_iterations},
            {"relaxation_iterations", relaxation_iterations},
            {"flats_assigned_at_pressure", final_pressure},
            {"flats_assigned", flats_assigned},
            {"path", path}};
  }

  PackPreparation::PackPreparation(const PreparationParameters &settings, const ContactLaw &law,
                                   const EquilibriumParameters &equilibrium)
      : PackPreparation(settings, law, equilibrium, [equilibrium](const ContactLaw &l) {
          return std::make_unique<QuasiStaticEquilibrium>(l, equilibrium);
        })
  {
  }

  PackPreparation::PackPreparation(const PreparationParameters &settings, const ContactLaw &law,
                                   const EquilibriumParameters &equilibrium, EquilibriumSolverFactory solver)
      : settings_(settings), hertz_(law), make_solver_(std::move(solver)), force_tolerance_(equilibrium.force_tolerance)
  {
    settings_.validate();
    hertz_.new_contact_flat_radius = 0.;
  }

  ContactLaw PackPreparation::law_after_preparation() const
  {
    ContactLaw law = hertz_;
    law.new_contact_flat_radius = settings_.new_contact_flat_radius;
    return law;
  }

  void PackPreparation::record(const std::string &label, const SpherePack &pack, const ContactMemoryMap &memory,
                               const EquilibriumReport &rep, PreparationResult &result) const
  {
    PreparationStage s;
    s.label = label;
    s.pressure = rep.pressure;
    s.box_side = pack.box[0];
    s.porosity = 1. - pack.sphere_volume() / pack.volume();
    s.iterations = rep.iterations;
    s.contacts = find_contacts(pack, memory, hertz_).size();
    s.relaxation_iterations = rep.relaxation_iterations;
    result.stages.push_back(s);
    result.equilibrium_iterations += rep.iterations;
    if (label != "jammed") result.relaxation_iterations += rep.relaxation_iterations;
    if (verbose_)
      std::cerr << "pscreep aggregate: preparation " << label << ": p = " << rep.pressure << " Pa, porosity "
                << s.porosity << ", " << s.contacts << " contacts, " << rep.iterations << " Newton + "
                << rep.relaxation_iterations << " FIRE iterations\n";
  }

  void PackPreparation::jam(SpherePack &pack, PreparationResult &result)
  {
    const ContactMemoryMap none(pack.size());
    const auto eq = make_solver_(hertz_);
    const double tolerance = std::max(force_tolerance_, settings_.jamming_force_tolerance);
    const double factor = 1. - settings_.jamming_strain_increment;
    for (unsigned int k = 1;; ++k)
      {
        if (1. - pack.sphere_volume() / pack.volume() < 0.2)
          throw ConvergenceError("preparation: the pack did not jam before porosity 0.2; "
                                 "check 'Preparation/Jamming pressure'");
        pack.strain_affinely(factor);
        // Loose states need not be exact: near jamming the relaxation of an increment is a
        // long rearrangement, and the cycles that follow are exact equilibria anyway. So an
        // increment relaxes (FIRE) for at most 'Jamming iterations per increment'.
        const EquilibriumReport rep = eq->relax_strain_controlled(pack, none, tolerance, settings_.jamming_iterations);
        result.relaxation_iterations += rep.relaxation_iterations;
        result.jamming_increments = k;
        if (rep.pressure > settings_.jamming_pressure)
          {
            record("jammed", pack, none, rep, result);
            result.jammed_box_side = pack.box[0];
            return;
          }
      }
  }

  void PackPreparation::cycle(SpherePack &pack, unsigned int c, PreparationResult &result)
  {
    const ContactMemoryMap none(pack.size());
    const auto eq = make_solver_(hertz_);
    const unsigned int m = settings_.pressure_increments;
    const double p_lo = settings_.unload_pressure, p_hi = settings_.max_pressure;
    for (unsigned int k = 1; k <= m; ++k)
      {
        const double p = p_lo + (p_hi - p_lo) * k / m;
        record("load " + std::to_string(c), pack, none, eq->solve_stress_controlled(pack, none, p), result);
      }
    for (unsigned int k = 1; k <= m; ++k)
      {
        const double p = p_hi - (p_hi - p_lo) * k / m;
        record("unload " + std::to_string(c), pack, none, eq->solve_stress_controlled(pack, none, p), result);
      }
  }

  unsigned int PackPreparation::assign_flats(const SpherePack &pack, ContactMemoryMap &memory,
                                             const ContactLaw &hertz_law)
  {
    ContactLaw hertz = hertz_law;
    hertz.new_contact_flat_radius = 0.;
    memory = ContactMemoryMap(pack.size());
    const std::vector<ContactForce> contacts = find_contacts(pack, memory, hertz);
    for (const ContactForce &c : contacts) memory.remember(pack, c.i, c.j, c.state.radius, c.distance);
    return contacts.size();
  }

  PreparationResult PackPreparation::run(SpherePack &pack, ContactMemoryMap &memory, bool verbose)
  {
    verbose_ = verbose;
    PreparationResult result;
    jam(pack, result);
    for (unsigned int c = 1; c <= settings_.cycles; ++c) cycle(pack, c, result);
    result.final_pressure = result.stages.back().pressure;
    result.flats_assigned = assign_flats(pack, memory, hertz_);
    return result;
  }
}  // namespace pscreep::aggregate_dem
