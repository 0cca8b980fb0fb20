// Input files and --set overrides: unknown or misspelt parameters and bad values are
// InputErrors with one-line messages.
#include "../../common/input_error.h"
#include "../../common/parameters.h"

#include <gtest/gtest.h>

#include <fstream>

using namespace pscreep;

namespace
{
  void declare(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Chain");
    declare_entry(prm, "Grain radius", 40e-6, dealii::Patterns::Double(0.), "m", "radius");
    prm.leave_subsection();
  }

  std::string write(const std::string &name, const std::string &text)
  {
    std::ofstream(name) << text;
    return name;
  }

  std::string message_of(dealii::ParameterHandler &prm, const std::string &file,
                         const std::vector<std::string> &sets)
  {
    try
      {
        read_parameters(prm, file, sets);
      }
    catch (const InputError &e)
      {
        return e.what();
      }
    return "";
  }
}  // namespace

TEST(Parameters, ReadsFileAndOverrides)
{
  dealii::ParameterHandler prm;
  declare(prm);
  read_parameters(prm, write("good.prm", "subsection Chain\n set Grain radius = 2e-5\nend\n"), {});
  prm.enter_subsection("Chain");
  EXPECT_EQ(prm.get_double("Grain radius"), 2e-5);
  prm.leave_subsection();
  read_parameters(prm, "", {"Chain/Grain radius = 3e-5"});
  prm.enter_subsection("Chain");
  EXPECT_EQ(prm.get_double("Grain radius"), 3e-5);
  prm.leave_subsection();
}

TEST(Parameters, UnknownAndInvalidAreErrors)
{
  dealii::ParameterHandler prm;
  declare(prm);
  std::string m = message_of(prm, write("misspelt.prm", "subsection Chain\n set Grain radiu = 2e-5\nend\n"), {});
  EXPECT_NE(m.find("Grain radiu"), std::string::npos) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos) << "message must be one line: " << m;

  m = message_of(prm, write("badsection.prm", "subsection Chian\n set Grain radius = 2e-5\nend\n"), {});
  EXPECT_FALSE(m.empty());

  m = message_of(prm, write("badvalue.prm", "subsection Chain\n set Grain radius = big\nend\n"), {});
  EXPECT_NE(m.find("big"), std::string::npos) << m;

  m = message_of(prm, "", {"Chain/Grain radus=1"});
  EXPECT_NE(m.find("Grain radus"), std::string::npos) << m;
  m = message_of(prm, "", {"Chain/Grain radius"});
  EXPECT_NE(m.find("expected"), std::string::npos) << m;
  m = message_of(prm, "no/such/file.prm", {});
  EXPECT_NE(m.find("no/such/file.prm"), std::string::npos) << m;
}

TEST(Parameters, DoubleLists)
{
  EXPECT_EQ(parse_double_list("x", "0.01, 0.05,0.1"), (std::vector<double>{0.01, 0.05, 0.1}));
  EXPECT_TRUE(parse_double_list("x", "").empty());
  EXPECT_THROW(parse_double_list("x", "0.1, abc"), InputError);
}
