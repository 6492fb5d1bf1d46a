#include <gtest/gtest.h>

#include "hyposcope/base/text.hpp"

namespace hyposcope {
namespace {

TEST(Text, SplitItemsKeepsEveryItemEmptyOnesToo) {
  EXPECT_EQ(splitItems("sh,veh,gegrh"), (std::vector<std::string>{"sh", "veh", "gegrh"}));
  EXPECT_EQ(splitItems("a,,b,"), (std::vector<std::string>{"a", "", "b", ""}));
  EXPECT_EQ(splitItems(""), (std::vector<std::string>{""}));
  EXPECT_EQ(splitItems("x;y", ';'), (std::vector<std::string>{"x", "y"}));
}

}  // namespace
}  // namespace hyposcope
