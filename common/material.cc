#include "material.h"

#include "input_error.h"
#include "parameters.h"

#include <deal.II/base/parameter_handler.h>

#include <cmath>

namespace pscreep
{
  double Material::dissolution_rate_Ks(double T) const
  {
    return Ks_prefactor * std::pow(10., -(Ks_a + Ks_b * T + Ks_c / T));
  }

  double Material::equilibrium_solubility_c0(double T) const
  {
    return c0_prefactor * std::pow(10., -(c0_a + c0_b / T));
  }

  double Material::molecular_diffusivity_Dm(double T) const
  {
    return Dm_prefactor * std::exp(-Dm_activation_energy / (gas_constant * T));
  }

  double Material::interface_diffusivity_Z(double T, double retardation_fr) const
  {
    return equilibrium_solubility_c0(T) * film_thickness * retardation_fr *
           molecular_diffusivity_Dm(T);
  }

  double Material::contact_modulus_grain_grain() const
  {
    return youngs_modulus / (1. - poisson_ratio * poisson_ratio);
  }

  double Material::contact_modulus_grain_wall() const
  {
    return 2. * contact_modulus_grain_grain();
  }

  ContactKinetics Material::kinetics(double T, double retardation_fr) const
  {
    require_positive("Temperature", T, "K");
    require_positive("Film retardation f_r", retardation_fr, "");
    ContactKinetics k;
    k.temperature = T;
    k.kT = boltzmann_constant * T;
    k.dissolution_rate_Ks = dissolution_rate_Ks(T);
    k.c0 = equilibrium_solubility_c0(T);
    k.interface_diffusivity_Z = interface_diffusivity_Z(T, retardation_fr);
    k.molecular_volume = molecular_volume;
    k.solid_density = solid_density;
    k.fluid_density = fluid_density;
    return k;
  }

  void Material::declare_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Double;
    const Material q;  // quartz defaults
    prm.enter_subsection("Material");
    declare_entry(prm, "Ks prefactor", q.Ks_prefactor, Double(0.), "m/s",
                  "K_s(T) = prefactor * 10^-(a + b T + c/T): prefactor (Rimstidt-Barnes rate times molar volume).");
    declare_entry(prm, "Ks a", q.Ks_a, Double(), "-", "K_s(T): constant a of the exponent.");
    declare_entry(prm, "Ks b", q.Ks_b, Double(), "1/K", "K_s(T): coefficient b of T in the exponent.");
    declare_entry(prm, "Ks c", q.Ks_c, Double(), "K", "K_s(T): coefficient c of 1/T in the exponent.");
    declare_entry(prm, "c0 prefactor", q.c0_prefactor, Double(0.), "-",
                  "c0(T) = prefactor * 10^-(a + b/T): equilibrium solute mass fraction.");
    declare_entry(prm, "c0 a", q.c0_a, Double(), "-", "c0(T): constant a of the exponent.");
    declare_entry(prm, "c0 b", q.c0_b, Double(), "K", "c0(T): coefficient b of 1/T in the exponent.");
    declare_entry(prm, "Dm prefactor", q.Dm_prefactor, Double(0.), "m^2/s",
                  "D_m(T) = prefactor * exp(-E/(R T)): molecular diffusivity in the pore fluid.");
    declare_entry(prm, "Dm activation energy", q.Dm_activation_energy, Double(0.), "J/mol",
                  "D_m(T): activation energy E.");
    declare_entry(prm, "Gas constant", q.gas_constant, Double(0.), "J/(mol K)",
                  "R in the D_m law (8.31036 for the quartz D_m law).");
    declare_entry(prm, "Film thickness", q.film_thickness, Double(0.), "m", "w, thickness of the fluid film in the contact.");
    declare_entry(prm, "Solid density", q.solid_density, Double(0.), "kg/m^3", "rho_s.");
    declare_entry(prm, "Fluid density", q.fluid_density, Double(0.), "kg/m^3", "rho_f.");
    declare_entry(prm, "Molecular volume", q.molecular_volume, Double(0.), "m^3",
                  "Omega_s = M/(rho_s N_A) of the solid.");
    declare_entry(prm, "Youngs modulus", q.youngs_modulus, Double(0.), "Pa", "E_Y of the grains.");
    declare_entry(prm, "Poisson ratio", q.poisson_ratio, Double(-1., 0.5), "-", "nu of the grains.");
    prm.leave_subsection();
  }

  void Material::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Material");
    Ks_prefactor = prm.get_double("Ks prefactor");
    Ks_a = prm.get_double("Ks a");
    Ks_b = prm.get_double("Ks b");
    Ks_c = prm.get_double("Ks c");
    c0_prefactor = prm.get_double("c0 prefactor");
    c0_a = prm.get_double("c0 a");
    c0_b = prm.get_double("c0 b");
    Dm_prefactor = prm.get_double("Dm prefactor");
    Dm_activation_energy = prm.get_double("Dm activation energy");
    gas_constant = prm.get_double("Gas constant");
    film_thickness = prm.get_double("Film thickness");
    solid_density = prm.get_double("Solid density");
    fluid_density = prm.get_double("Fluid density");
    molecular_volume = prm.get_double("Molecular volume");
    youngs_modulus = prm.get_double("Youngs modulus");
    poisson_ratio = prm.get_double("Poisson ratio");
    prm.leave_subsection();
    validate();
  }

  void Material::validate() const
  {
    require_positive("Material/Ks prefactor", Ks_prefactor, "m/s");
    require_positive("Material/c0 prefactor", c0_prefactor, "");
    require_positive("Material/Dm prefactor", Dm_prefactor, "m^2/s");
    require_positive("Material/Gas constant", gas_constant, "J/(mol K)");
    require_positive("Material/Film thickness", film_thickness, "m");
    require_positive("Material/Solid density", solid_density, "kg/m^3");
    require_positive("Material/Fluid density", fluid_density, "kg/m^3");
    require_positive("Material/Molecular volume", molecular_volume, "m^3");
    require_positive("Material/Youngs modulus", youngs_modulus, "Pa");
    if (!(poisson_ratio > -1. && poisson_ratio < 0.5))
      throw_out_of_range("Material/Poisson ratio", poisson_ratio, "in (-1, 0.5)");
  }
}  // namespace pscreep
