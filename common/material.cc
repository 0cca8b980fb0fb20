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
    return equilibrium_solubility_c0(T) * film_thickness * retardation_fr * molecular_diffusivity_Dm(T);
  }

  double Material::contact_modulus_grain_grain() const { return youngs_modulus / (1. - poisson_ratio * poisson_ratio); }

  double Material::contact_modulus_grain_wall() const { return 2. * contact_modulus_grain_grain(); }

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

  void Material::add_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Double;
    prm.enter_subsection("Material");
    add_parameter(prm, "Ks prefactor", Ks_prefactor, "m/s",
                  "K_s(T) = prefactor * 10^-(a + b T + c/T): prefactor (Rimstidt-Barnes rate times molar volume).",
                  Double(0.));
    add_parameter(prm, "Ks a", Ks_a, "-", "K_s(T): constant a of the exponent.", Double());
    add_parameter(prm, "Ks b", Ks_b, "1/K", "K_s(T): coefficient b of T in the exponent.", Double());
    add_parameter(prm, "Ks c", Ks_c, "K", "K_s(T): coefficient c of 1/T in the exponent.", Double());
    add_parameter(prm, "c0 prefactor", c0_prefactor, "-",
                  "c0(T) = prefactor * 10^-(a + b/T): equilibrium solute mass fraction.", Double(0.));
    add_parameter(prm, "c0 a", c0_a, "-", "c0(T): constant a of the exponent.", Double());
    add_parameter(prm, "c0 b", c0_b, "K", "c0(T): coefficient b of 1/T in the exponent.", Double());
    add_parameter(prm, "Dm prefactor", Dm_prefactor, "m^2/s",
                  "D_m(T) = prefactor * exp(-E/(R T)): molecular diffusivity in the pore fluid.", Double(0.));
    add_parameter(prm, "Dm activation energy", Dm_activation_energy, "J/mol", "D_m(T): activation energy E.",
                  Double(0.));
    add_parameter(prm, "Gas constant", gas_constant, "J/(mol K)", "R in the D_m law (8.31036 for the quartz D_m law).",
                  Double(0.));
    add_parameter(prm, "Film thickness", film_thickness, "m", "w, thickness of the fluid film in the contact.",
                  Double(0.));
    add_parameter(prm, "Solid density", solid_density, "kg/m^3", "rho_s.", Double(0.));
    add_parameter(prm, "Fluid density", fluid_density, "kg/m^3", "rho_f.", Double(0.));
    add_parameter(prm, "Molecular volume", molecular_volume, "m^3", "Omega_s = M/(rho_s N_A) of the solid.",
                  Double(0.));
    add_parameter(prm, "Youngs modulus", youngs_modulus, "Pa", "E_Y of the grains.", Double(0.));
    add_parameter(prm, "Poisson ratio", poisson_ratio, "-", "nu of the grains.", Double(-1., 0.5));
    prm.leave_subsection();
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
