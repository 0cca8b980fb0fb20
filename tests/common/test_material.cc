// The quartz defaults reproduce the reference values of docs/physics.md at 873 K, to half a
// unit of the last digit quoted there.
#include "../../common/input_error.h"
#include "../../common/material.h"
#include "../../common/parameters.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pscreep;

namespace
{
  // |value/reference - 1| <= half a unit in the last of `digits` significant digits.
  void expect_to_quoted_digits(double value, double reference, int digits)
  {
    const double ulp = std::pow(10., std::floor(std::log10(std::abs(reference))) - (digits - 1));
    EXPECT_LE(std::abs(value - reference), 0.5 * ulp) << value << " vs " << reference;
  }
}  // namespace

TEST(Material, QuartzReferenceValuesAt873K)
{
  const Material q;
  const double T = 873.;
  expect_to_quoted_digits(q.dissolution_rate_Ks(T), 9.92e-11, 3);
  expect_to_quoted_digits(q.equilibrium_solubility_c0(T), 1.653e-3, 4);
  expect_to_quoted_digits(q.molecular_diffusivity_Dm(T), 1.138e-7, 4);
  expect_to_quoted_digits(q.interface_diffusivity_Z(T, 1.), 1.88e-18, 3);
  expect_to_quoted_digits(q.interface_diffusivity_Z(T, 1e-3), 1.88e-21, 3);
}

TEST(Material, ContactModuli)
{
  const Material q;
  const double Es = 94.5e9 / (1. - 0.074 * 0.074);
  EXPECT_NEAR(q.contact_modulus_grain_grain() / Es, 1., 1e-15);
  EXPECT_NEAR(q.contact_modulus_grain_wall() / (2. * Es), 1., 1e-15);
}

TEST(Material, KineticsBundle)
{
  const Material q;
  const ContactKinetics k = q.kinetics(873., 1e-3);
  EXPECT_DOUBLE_EQ(k.dissolution_rate_Ks, q.dissolution_rate_Ks(873.));
  EXPECT_DOUBLE_EQ(k.interface_diffusivity_Z, q.interface_diffusivity_Z(873., 1e-3));
  EXPECT_NEAR(k.stress_to_driving_force(), 3.768e-29 / (1.380649e-23 * 873.), 1e-30);
  EXPECT_THROW(q.kinetics(0., 1.), InputError);
  EXPECT_THROW(q.kinetics(873., 0.), InputError);
}

TEST(Material, EveryValueIsAParameter)
{
  Material m;
  dealii::ParameterHandler prm;
  m.add_parameters(prm);
  read_parameters(prm, "", {"Material/Youngs modulus=70e9", "Material/Ks prefactor=1", "Material/Film thickness=2e-8"});
  m.validate();
  EXPECT_EQ(m.youngs_modulus, 70e9);
  EXPECT_EQ(m.Ks_prefactor, 1.);
  EXPECT_NEAR(m.interface_diffusivity_Z(873., 1.), 2. * Material().interface_diffusivity_Z(873., 1.), 1e-30);
}

TEST(Material, RejectsNonPhysicalValues)
{
  Material m;
  dealii::ParameterHandler prm;
  m.add_parameters(prm);
  read_parameters(prm, "", {"Material/Poisson ratio=0.5"});
  try
    {
      m.validate();
      FAIL() << "nu = 0.5 accepted";
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("Material/Poisson ratio"), std::string::npos);
    }
}
