// Laws as plugins: two test laws, each one file with its registration line
// (linear_stress_rate_law.cc, flat_punch_contact_law.cc), linked only into this test, are
// chosen by name in a parameter file and give their analytic values, alone and in the chain.
#include "../../chain/grain_chain.h"
#include "../../common/contact_family.h"
#include "../../common/input_error.h"
#include "../../common/parameters.h"
#include "../../laws/digby_contact_law.h"
#include "../../laws/eq7_rate_law.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace pscreep;
using namespace pscreep::laws;
using namespace pscreep::chain;

namespace
{
  // Both law sections, bound.
  struct Laws
  {
    RateLawParameters rate;
    ContactLawParameters contact;
  };

  // A parameter file that selects the two test laws.
  void read_test_laws(dealii::ParameterHandler &prm, Laws &laws)
  {
    const std::string file = "test_laws.prm";
    std::ofstream(file) << "subsection Rate law\n  set Model = linear stress\n"
                           "  subsection Linear stress\n    set Coefficient = 2.5\n  end\nend\n"
                           "subsection Contact law\n  set Model = flat punch\nend\n";
    laws.rate.add_parameters(prm);
    laws.contact.add_parameters(prm);
    read_parameters(prm, file, {});
  }
}  // namespace

TEST(LawPlugins, RateLawChosenByName)
{
  Laws laws;
  dealii::ParameterHandler prm;
  read_test_laws(prm, laws);
  const auto law = create_rate_law(laws.rate);
  EXPECT_EQ(law->description(), "linear stress, C = 2.5");
  const ContactKinetics k = Material().kinetics(873., 1.);
  const double N = 0.5, a = 10e-6;
  const double expected =
    2.5 * k.dissolution_rate_Ks * k.molecular_volume / (boltzmann_constant * 873.) * N / (pi * a * a);
  EXPECT_NEAR(law->convergence_rate(k, N, a) / expected, 1., 1e-14);
  // The built-in laws are still there.
  EXPECT_TRUE(RateLawRegistry::instance().has("eq7"));
  EXPECT_TRUE(ContactLawRegistry::instance().has("digby"));
}

TEST(LawPlugins, ContactLawChosenByName)
{
  Laws laws;
  dealii::ParameterHandler prm;
  read_test_laws(prm, laws);
  const auto law = create_contact_law(laws.contact);
  EXPECT_EQ(law->description(), "flat punch");
  const double E = 1e11, a0 = 5e-6;
  const ContactState s = law->state_from_force(E, 40e-6, a0, 0.2);
  EXPECT_DOUBLE_EQ(s.approach, 0.2 / (E * a0));
  EXPECT_DOUBLE_EQ(s.radius, a0);
  EXPECT_DOUBLE_EQ(law->elastic_energy(E, 40e-6, a0, s.approach), 0.5 * 0.2 * s.approach);
}

TEST(LawPlugins, ChainUsesTheChosenLaws)
{
  Laws laws;
  dealii::ParameterHandler prm;
  read_test_laws(prm, laws);
  const auto rate_law = create_rate_law(laws.rate);
  const auto contact_law = create_contact_law(laws.contact);
  const Material q;
  ChainSetup setup;
  setup.n_grains = 3;
  const GrainChain chain(setup, q, *contact_law);
  // Oedometric force N = 4 r^2 p at every contact; each contact shortens by N/(E* a0).
  const double r = setup.radius, N = 4. * r * r * setup.pressure;
  const FamilyContact gg = FamilyContact::identical_grains(ContactFamily::grain_grain, r);
  const FamilyContact gw = FamilyContact::identical_grains(ContactFamily::grain_wall, r);
  const double a_gg = setup.initial_flat_grain_grain, a_gw = setup.initial_flat_grain_wall;
  const double L0 = 2. * (gw.centre_distance(a_gw) - N / (gw.contact_modulus(q) * a_gw)) +
                    2. * (gg.centre_distance(a_gg) - N / (gg.contact_modulus(q) * a_gg));
  EXPECT_NEAR(chain.initial_wall_distance() / L0, 1., 1e-14);

  const ChainState s = chain.equilibrium(std::vector<double>(chain.n_contacts(), 0.));
  std::vector<double> rates;
  const ContactKinetics k = q.kinetics(873., 1.);
  chain.convergence_rates(s, k, *rate_law, rates);
  const double X = k.stress_to_driving_force() * N / pi;
  EXPECT_NEAR(rates[0] / (2.5 * k.dissolution_rate_Ks * X / (a_gw * a_gw)), 1., 1e-13);
  EXPECT_NEAR(rates[1] / (2.5 * k.dissolution_rate_Ks * X / (a_gg * a_gg)), 1., 1e-13);

  // Digby through the interface is the same as the default chain.
  const DigbyContactLaw digby;
  const GrainChain digby_chain(setup, q, digby);
  EXPECT_EQ(digby_chain.initial_wall_distance(), GrainChain(setup, q).initial_wall_distance());
}

TEST(LawPlugins, UnknownModelIsAnInputError)
{
  ContactLawParameters contact;
  dealii::ParameterHandler prm;
  contact.add_parameters(prm);
  EXPECT_THROW(read_parameters(prm, "", {"Contact law/Model=hertzz"}), InputError);
}
