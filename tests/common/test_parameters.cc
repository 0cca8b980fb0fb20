// Input files and --set overrides: unknown or misspelt parameters and bad values are
// InputErrors with one-line messages.
#include "../../common/input_error.h"
#include "../../common/parameters.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace pscreep;

namespace
{
  // The member the entry of the tests below is bound to (each declare() binds it anew).
  double bound_radius = 0.;

  void declare(dealii::ParameterHandler &prm)
  {
    bound_radius = 40e-6;
    prm.enter_subsection("Chain");
    add_parameter(prm, "Grain radius", bound_radius, "m", "radius", dealii::Patterns::Double(0.));
    prm.leave_subsection();
  }

  // The value as the ParameterHandler holds it; the bound member must agree.
  double grain_radius(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Chain");
    const double r = prm.get_double("Grain radius");
    prm.leave_subsection();
    EXPECT_EQ(bound_radius, r);
    return r;
  }

  std::string write(const std::string &name, const std::string &text)
  {
    std::ofstream(name) << text;
    return name;
  }

  std::string message_of(dealii::ParameterHandler &prm, const std::string &file, const std::vector<std::string> &sets)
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
  EXPECT_EQ(grain_radius(prm), 2e-5);
  read_parameters(prm, "", {"Chain/Grain radius = 3e-5"});
  EXPECT_EQ(grain_radius(prm), 3e-5);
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

// Lists: an empty item (",,", a trailing comma) is a mistake, not a value to skip.
TEST(Parameters, DoubleListsRejectEmptyItemsAndNonFinite)
{
  for (const char *bad : {"0.1,,0.2", "0.1, 0.2,", ",0.1", "0.1, nan", "inf", "1e400", "1e-400", "4e-320"})
    EXPECT_THROW(parse_double_list("x", bad), InputError) << bad;
  EXPECT_EQ(parse_double_list("x", "0, -2.5e-300"), (std::vector<double>{0., -2.5e-300}));
}

// Underflowing and subnormal numbers match deal.II's Double pattern and used to fail later,
// inside get_double(), with a stack trace: now they are one-line errors naming the entry.
TEST(Parameters, SubnormalAndUnderflowingValuesAreErrors)
{
  for (const std::string v : {"1e-400", "4e-320", "1e400", "nan", "-inf"})
    {
      dealii::ParameterHandler prm;
      declare(prm);
      std::string m = message_of(prm, "", {"Chain/Grain radius=" + v});
      EXPECT_NE(m.find("Chain/Grain radius"), std::string::npos) << v << ": " << m;
      m = message_of(prm, write("subnormal.prm", "subsection Chain\n set Grain radius = " + v + "\nend\n"), {});
      EXPECT_NE(m.find("Grain radius"), std::string::npos) << v << ": " << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
}

// Windows line ends and a UTF-8 byte-order mark read like the plain file.
TEST(Parameters, CrlfAndByteOrderMarkParseLikeThePlainFile)
{
  dealii::ParameterHandler prm;
  declare(prm);
  read_parameters(prm, write("crlf.prm", "\xEF\xBB\xBFsubsection Chain\r\n set Grain radius = 2.5e-5\r\nend\r\n"), {});
  EXPECT_EQ(grain_radius(prm), 2.5e-5);
}

// include: cycles (which overflowed the stack), directories, missing files are errors naming
// the file; a real include works and an error in it names the included file and its line.
TEST(Parameters, IncludesAreCheckedAndExpanded)
{
  dealii::ParameterHandler prm;
  declare(prm);
  write("inc_self.prm", "include inc_self.prm\n");
  write("inc_a.prm", "subsection Chain\ninclude inc_b.prm\nend\n");
  write("inc_b.prm", "include inc_a.prm\n");
  std::filesystem::create_directories("inc_dir");
  write("inc_dir.prm", "include inc_dir\n");
  EXPECT_NE(message_of(prm, "inc_self.prm", {}).find("includes itself"), std::string::npos);
  EXPECT_NE(message_of(prm, "inc_a.prm", {}).find("includes itself"), std::string::npos);
  EXPECT_NE(message_of(prm, "inc_dir.prm", {}).find("directory"), std::string::npos);
  EXPECT_NE(message_of(prm, "inc_dir", {}).find("directory"), std::string::npos);
  EXPECT_NE(message_of(prm, write("empty.prm", "# nothing\n"), {}).find("sets no parameter"), std::string::npos);

  write("inc_inner.prm", "# a comment\n set Grain radius = 3e-5\n");
  read_parameters(prm, write("inc_outer.prm", "subsection Chain\n  include inc_inner.prm\nend\n"), {});
  EXPECT_EQ(grain_radius(prm), 3e-5);
  write("inc_inner_bad.prm", "# a comment\n set Grain radiuss = 3e-5\n");
  const std::string m =
    message_of(prm, write("inc_outer_bad.prm", "subsection Chain\n  include inc_inner_bad.prm\nend\n"), {});
  EXPECT_NE(m.find("line 2 of file 'inc_inner_bad.prm'"), std::string::npos) << m;
}

TEST(Parameters, ControlBytesAreRejectedWithoutEcho)
{
  dealii::ParameterHandler prm;
  declare(prm);
  const std::string m =
    message_of(prm, write("binary.prm", std::string("subsection Chain\n set Grain radius = \x01\x02\nend\n")), {});
  EXPECT_NE(m.find("binary.prm"), std::string::npos) << m;
  EXPECT_EQ(m.find('\x01'), std::string::npos);
}

namespace
{
  enum class Mode
  {
    slow,
    fast
  };

  // One member of each kind the idiom binds.
  struct Section
  {
    double length = 40e-6;
    unsigned int count = 3;
    bool flag = true;
    std::string name = "a";
    Mode mode = Mode::fast;
    NumberList levels{"0, 40e6, 1e-3"};

    void add_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("S");
      add_parameter(prm, "Length", length, "m", "a length", dealii::Patterns::Double(0.));
      add_parameter(prm, "Count", count, "-", "a count", dealii::Patterns::Integer(1));
      add_parameter(prm, "Flag", flag, "-", "a flag");
      add_parameter(prm, "Name", name, "-", "a name", dealii::Patterns::Selection("a|b"));
      add_parameter(prm, "Mode", mode, {{"slow", Mode::slow}, {"fast", Mode::fast}}, "-", "a mode");
      add_parameter(prm, "Levels", levels, "Pa", "a list", dealii::Patterns::Anything());
      prm.leave_subsection();
    }
  };

  std::string get(dealii::ParameterHandler &prm, const std::string &name)
  {
    prm.enter_subsection("S");
    const std::string v = prm.get(name);
    prm.leave_subsection();
    return v;
  }
}  // namespace

TEST(Parameters, BoundMembersKeepTheirDefaultsAsTextAndFollowFileAndSet)
{
  Section s;
  dealii::ParameterHandler prm;
  s.add_parameters(prm);
  // The declared defaults are the members' initialisers, written as an input file would.
  EXPECT_EQ(get(prm, "Length"), "4e-05");
  EXPECT_EQ(get(prm, "Count"), "3");
  EXPECT_EQ(get(prm, "Flag"), "true");
  EXPECT_EQ(get(prm, "Mode"), "fast");
  EXPECT_EQ(get(prm, "Levels"), "0, 40e6, 1e-3");
  EXPECT_EQ(s.levels.values, (std::vector<double>{0., 40e6, 1e-3}));
  std::ostringstream doc;
  prm.print_parameters(doc, dealii::ParameterHandler::OutputStyle::JSON);
  EXPECT_NE(doc.str().find("[m] a length"), std::string::npos) << doc.str();

  read_parameters(prm, write("bound.prm", "subsection S\n set Length = 2.5e-6\n set Mode = slow\nend\n"),
                  {"S/Count=7", "S/Flag=false", "S/Name=b", "S/Levels=1, 2.5", "S/Length=0.125"});
  EXPECT_EQ(s.length, 0.125);  // the last --set wins over the file
  EXPECT_EQ(s.count, 7u);
  EXPECT_FALSE(s.flag);
  EXPECT_EQ(s.name, "b");
  EXPECT_EQ(s.mode, Mode::slow);
  EXPECT_EQ(s.levels.values, (std::vector<double>{1., 2.5}));
  EXPECT_EQ(s.levels.text, "1, 2.5");
}

TEST(Parameters, BadListItemsAreNamedByCheck)
{
  Section s;
  dealii::ParameterHandler prm;
  s.add_parameters(prm);
  read_parameters(prm, "", {"S/Levels=1,,2"});
  try
    {
      s.levels.check("S/Levels");
      ADD_FAILURE() << "an empty item must be an error";
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("'S/Levels': empty item"), std::string::npos) << e.what();
    }
  EXPECT_THROW(read_parameters(prm, "", {"S/Count=0"}), InputError);      // below the pattern's bound
  EXPECT_THROW(read_parameters(prm, "", {"S/Mode=medium"}), InputError);  // not a name of the selection
  EXPECT_EQ(s.mode, Mode::fast);
}
