#include "params/parameters.h"

#include <gtest/gtest.h>

using namespace hotpress::parameters;

TEST(Patterns, NumberRangesAndDescriptions)
{
  const auto p = positive(1000.0, "MPa");
  EXPECT_TRUE(p.match("30"));
  EXPECT_TRUE(p.match(" 1000 "));
  EXPECT_FALSE(p.match("0"));
  EXPECT_FALSE(p.match("-5"));
  EXPECT_FALSE(p.match("1000.5"));
  EXPECT_FALSE(p.match("thirty"));
  EXPECT_FALSE(p.match("nan"));
  EXPECT_EQ(p.description(), "a number in (0, 1000] MPa");
  EXPECT_TRUE(non_negative(1, "").match("0"));
}

TEST(Patterns, TableValidatesOrderAndRange)
{
  const Table t("temperature [degC]", -273.15, 3000, "E [GPa]", 0.001, 2000);
  EXPECT_TRUE(t.match("20:183, 1400:150"));
  EXPECT_TRUE(t.match("20:183"));
  EXPECT_FALSE(t.match("1400:150, 20:183"));
  EXPECT_FALSE(t.match("20:183, 1400"));
  EXPECT_FALSE(t.match("20:-1"));
  EXPECT_FALSE(t.match(""));
  const auto table = parse_table("20:183, 1400:150", "E(T)");
  EXPECT_DOUBLE_EQ(table(710.0), 166.5);
  EXPECT_EQ(table_text(table), "20:183, 1400:150");
}

TEST(Patterns, DerivedOrNumber)
{
  const auto p = DerivedOrNumber(positive(10.0, "J/m^2"));
  EXPECT_TRUE(p.match("derived"));
  EXPECT_TRUE(p.match("1.57"));
  EXPECT_FALSE(p.match("-1"));
  EXPECT_FALSE(p.match("computed"));

  dealii::ParameterHandler prm;
  prm.declare_entry("surface energy [J/m^2]", "derived", p, "doc");
  EXPECT_FALSE(get_derived_or_number(prm, "surface energy [J/m^2]").has_value());
  prm.set("surface energy [J/m^2]", "1.5");
  EXPECT_DOUBLE_EQ(*get_derived_or_number(prm, "surface energy [J/m^2]"), 1.5);
  const KeywordOrNumber rigid("rigid", "does not deform", positive(1e6, "GPa"));
  EXPECT_TRUE(rigid.match("rigid"));
  EXPECT_FALSE(rigid.match("derived"));
  EXPECT_FALSE(get_keyword_or_number("rigid", "rigid").has_value());
  EXPECT_NE(rigid.description().find("'rigid' (does not deform)"), std::string::npos);
}

namespace
{
  enum class Mode
  {
    a,
    b
  };
}

TEST(Patterns, ChoicesDrivePatternDocAndParse)
{
  const Choices<Mode> c{{{"alpha", Mode::a, "first"}, {"beta", Mode::b, "second"}}};
  EXPECT_TRUE(c.pattern().match("beta"));
  EXPECT_FALSE(c.pattern().match("gamma"));
  EXPECT_EQ(c.parse("alpha"), Mode::a);
  EXPECT_EQ(c.name(Mode::b), "beta");
  EXPECT_NE(c.doc().find("beta: second"), std::string::npos);
}
