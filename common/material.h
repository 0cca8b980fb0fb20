// Material data of the solid and the pore fluid (docs/physics.md, "Quartz defaults").
// Every constant is a run-time parameter; the quartz values are only defaults.
#pragma once

#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace pscreep
{
  /// Physical constants (SI). Boltzmann constant in J/K.
  constexpr double boltzmann_constant = 1.380649e-23;
  constexpr double pi = 3.14159265358979323846;

  /// The kinetic and transport coefficients at one temperature and one film retardation,
  /// i.e. everything eq. 3, eq. 4 and eq. 7 need, evaluated once.
  struct ContactKinetics
  {
    double temperature;              // K
    double kT;                       // J
    double dissolution_rate_Ks;      // m/s
    double c0;                       // equilibrium solute mass fraction (-)
    double interface_diffusivity_Z;  // c0 w f_r D_m, m^3/s
    double molecular_volume;         // Omega_s, m^3
    double solid_density;            // rho_s, kg/m^3
    double fluid_density;            // rho_f, kg/m^3

    /// Omega_s / (k T), 1/Pa: turns an effective stress into a chemical driving force.
    double stress_to_driving_force() const { return molecular_volume / kT; }
  };

  /// Solid (quartz by default) and fluid properties with the temperature laws of docs/physics.md:
  ///   K_s(T) = Ks_prefactor * 10^-(Ks_a + Ks_b T + Ks_c / T)        m/s
  ///   c0(T)  = c0_prefactor * 10^-(c0_a + c0_b / T)
  ///   D_m(T) = Dm_prefactor * exp(-Dm_activation_energy / (R T))   m^2/s
  struct Material
  {
    // Dissolution rate coefficient (Rimstidt-Barnes rate times molar volume).
    double Ks_prefactor = 2.27;  // m/s
    double Ks_a = 3.826;
    double Ks_b = 0.002028;  // 1/K
    double Ks_c = 4158.;     // K
    // Equilibrium solubility (mass fraction).
    double c0_prefactor = 0.055;
    double c0_a = 0.254;
    double c0_b = 1107.12;  // K
    // Molecular diffusivity of silica in the pore fluid.
    double Dm_prefactor = 9e-7;            // m^2/s
    double Dm_activation_energy = 15000.;  // J/mol
    double gas_constant = 8.31036;         // J/(mol K), the value used with the D_m law

    double film_thickness = 1e-8;         // w, m
    double solid_density = 2648.;         // rho_s, kg/m^3
    double fluid_density = 1000.;         // rho_f, kg/m^3
    double molecular_volume = 3.768e-29;  // Omega_s, m^3
    double youngs_modulus = 94.5e9;       // E_Y, Pa
    double poisson_ratio = 0.074;         // nu

    double dissolution_rate_Ks(double T) const;        // m/s
    double equilibrium_solubility_c0(double T) const;  // -
    double molecular_diffusivity_Dm(double T) const;   // m^2/s
    /// Z = c0 w f_r D_m, m^3/s.
    double interface_diffusivity_Z(double T, double retardation_fr) const;

    /// Contact modulus of two grains of this solid: E* = E_Y / (1 - nu^2).
    double contact_modulus_grain_grain() const;
    /// Contact modulus of one grain on a rigid wall: 2 E_Y / (1 - nu^2) (docs/physics.md, "Contact families").
    double contact_modulus_grain_wall() const;

    ContactKinetics kinetics(double T, double retardation_fr) const;

    /// Section "Material" of an input file, bound to the members (common/parameters.h).
    void add_parameters(dealii::ParameterHandler &prm);
    /// Throws InputError for non-physical values.
    void validate() const;
  };
}  // namespace pscreep
