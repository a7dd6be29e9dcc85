#include "common/text.h"

#include <gtest/gtest.h>

using hotpress::split;
using hotpress::split_list;
using hotpress::trim;

TEST(Text, TrimRemovesTheGivenWhitespaceOnly)
{
  EXPECT_EQ(trim("  a b \t\r\n"), "a b");
  EXPECT_EQ(trim(" \t "), "");
  EXPECT_EQ(trim(" 5\n", " \t"), "5\n"); // the parameter patterns trim blanks and tabs only
}

TEST(Text, SplitKeepsEveryFieldAsItIs)
{
  EXPECT_EQ(split("a, b,,c", ','), (std::vector<std::string>{"a", " b", "", "c"}));
  EXPECT_EQ(split("a,", ','), (std::vector<std::string>{"a", ""}));
  EXPECT_TRUE(split("", ',').empty());
}

TEST(Text, SplitListTrimsAndDropsEmptyFields)
{
  EXPECT_EQ(split_list(" 1e18 , 1e17,, "), (std::vector<std::string>{"1e18", "1e17"}));
  EXPECT_TRUE(split_list(" , ").empty());
}
